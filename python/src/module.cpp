// The Python module `pedgait` (docs/python.md): the planner, the simulations and the logs from
// Python and NumPy. The binding converts; the planning is the C++ library's own (nothing of the
// planner is re-derived here). Long calls release the GIL; a Planner shared by threads takes one
// call at a time (PyPlanner::Guard).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <optional>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "pedgait/errors.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/planner.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/run_log.hpp"
#include "run_support.hpp"
#ifdef PEDGAIT_HAVE_BASELINES
#include "bench_options.hpp"
#include "pedgait/baselines/bench.hpp"
#endif

namespace py = pybind11;
using namespace pedgait;
using namespace pybind11::literals;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// pedgait.ConfigError (a ValueError): bad input, with the CLI's message (file, line, field)
PyObject* g_config_error = nullptr;

// Text from C++ as a Python str, its bytes decoded as UTF-8 with the error handler `errors`
// ("strict", "surrogateescape", "backslashreplace"): a new reference, or null with the Python
// error set where they do not decode.
PyObject* decode_utf8(std::string_view text, const char* errors) {
  return PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), errors);
}

// a < b for Python ints (false where the comparison fails)
bool int_below(const py::int_& a, const py::int_& b) {
  return PyObject_RichCompareBool(a.ptr(), b.ptr(), Py_LT) == 1;
}

[[noreturn]] void raise_config(const std::string& message, const std::string& file, int line,
                               const std::string& field) {
  // a path's bytes that are not UTF-8 (os.fsencode of a name with surrogates) are kept as
  // os.fsdecode keeps them in the file, and shown escaped in the message
  const auto text = [](const std::string& t, const char* errors) {
    PyObject* o = decode_utf8(t, errors);
    if (!o) throw py::error_already_set();
    return py::reinterpret_steal<py::object>(o);
  };
  py::object type = py::reinterpret_borrow<py::object>(g_config_error);
  py::object e = type(text(message, "backslashreplace"));
  e.attr("file") = file.empty() ? py::object(py::none()) : text(file, "surrogateescape");
  e.attr("line") = line > 0 ? py::object(py::int_(line)) : py::object(py::none());
  e.attr("field") = field.empty() ? py::object(py::none()) : text(field, "backslashreplace");
  PyErr_SetObject(g_config_error, e.ptr());
  throw py::error_already_set();
}

// The digits of a Python int; Python refuses the text of one past 4300 digits.
std::string int_text(const py::int_& v) {
  PyObject* text = PyObject_Str(v.ptr());
  if (!text) {
    PyErr_Clear();
    return "a number of more than 4300 digits";
  }
  return py::reinterpret_steal<py::str>(text).cast<std::string>();
}

// An argument for `field` that must be a whole number: a Python int, or any object with
// __index__ (a NumPy integer); anything else is a TypeError naming the field.
py::int_ index_arg(const py::object& v, const char* field) {
  if (!PyIndex_Check(v.ptr())) {
    throw py::type_error(std::string(field) + ": must be an int, not " +
                         py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>());
  }
  PyObject* i = PyNumber_Index(v.ptr());
  if (!i) throw py::error_already_set();
  return py::reinterpret_steal<py::int_>(i);
}

// A Python int given for `field` as the C++ integer T. One that T cannot hold is a ConfigError
// naming the field (pybind11 would raise a TypeError, "incompatible function arguments"): with
// `range`, the command line's message for the flag's range, else T's range.
template <class T>
T whole_number(const py::object& arg, const char* field, const cli::OptionRange* range = nullptr) {
  static_assert(std::is_integral_v<T>);
  const py::int_ v = index_arg(arg, field);
  if constexpr (std::is_signed_v<T>) {
    int overflow = 0;
    const long long x = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
    if (overflow == 0 && !PyErr_Occurred() && x >= std::numeric_limits<T>::min() &&
        x <= std::numeric_limits<T>::max()) {
      return static_cast<T>(x);
    }
  } else if (!int_below(v, py::int_(0))) {
    const unsigned long long x = PyLong_AsUnsignedLongLong(v.ptr());
    if (!PyErr_Occurred() && x <= std::numeric_limits<T>::max()) return static_cast<T>(x);
  }
  PyErr_Clear();
  if (range) {
    // past a double's range: +-inf
    double x = PyLong_AsDouble(v.ptr());
    if (PyErr_Occurred()) {
      PyErr_Clear();
      x = int_below(v, py::int_(0)) ? -std::numeric_limits<double>::infinity()
                                     : std::numeric_limits<double>::infinity();
    }
    cli::check_range(*range, x);
  }
  throw ConfigError(field, "must be a whole number from " +
                               std::to_string(std::numeric_limits<T>::min()) + " to " +
                               std::to_string(std::numeric_limits<T>::max()) + ", not " +
                               int_text(v));
}

std::vector<std::string> names_of(const Robot& robot) {
  return robot.leg_names();
}

const char* event_names[] = {"lift",           "swing",         "place",
                             "forced_placing", "touchdown",     "no_contact",
                             "swing_timeout",  "early_placing", "lift_again"};

std::vector<std::string> events_of(std::uint16_t bits) {
  std::vector<std::string> out;
  for (int b = 0; b < 9; ++b) {
    if (bits & (1u << b)) out.emplace_back(event_names[b]);
  }
  return out;
}

const char* limit_reason_text(LimitReason r) {
  switch (r) {
    case LimitReason::kNone:
      return "none";
    case LimitReason::kAbsoluteBound:
      return "absolute_bound";
    case LimitReason::kWorkspace:
      return "workspace";
    case LimitReason::kAcceleration:
      return "acceleration";
    case LimitReason::kStability:
      return "stability";
  }
  return "unknown";
}

Phase phase_from(const std::string& s) {
  for (Phase p : {Phase::kSupport, Phase::kLifting, Phase::kSwinging, Phase::kPlacing}) {
    if (s == phase_name(p)) return p;
  }
  throw py::value_error("phase: one of support, lifting, swinging, placing, not '" + s + "'");
}

// ---- one cycle's output, converted when read (update() itself copies one struct)

struct LegView {
  LegOutput leg;
  std::string name;
};

struct OutputView {
  PlannerOutput out;
  std::shared_ptr<const std::vector<std::string>> names;

  py::object leg_name(int i) const {
    if (i < 0 || i >= static_cast<int>(names->size())) return py::none();
    return py::str((*names)[static_cast<std::size_t>(i)]);
  }
};

// ---- the planner

// a Gait, a built-in gait's name or a gait file (str or os.PathLike); anything else is a TypeError
// (it was pybind11's RuntimeError "Unable to cast Python instance to C++ type")
GaitSpec gait_from(const py::object& g, const Robot& robot) {
  if (py::isinstance<GaitSpec>(g)) return g.cast<GaitSpec>();
  if (py::isinstance<py::str>(g)) return resolve_gait(g.cast<std::string>(), robot);
  if (py::hasattr(g, "__fspath__")) {
    return resolve_gait(py::module_::import("os").attr("fspath")(g).cast<std::string>(), robot);
  }
  throw py::type_error(std::string("gait: a Gait, a gait's name or a gait file (str or path), not ") +
                       Py_TYPE(g.ptr())->tp_name);
}

PlannerRules rules_from(const std::string& text) {
  PlannerRules r{};
  if (!parse_rules(text, r)) {
    raise_config("rules: 'paper' or 'improved', not '" + text + "'", "", 0, "rules");
  }
  return r;
}

// One Planner object may be shared by Python threads: every call that reads or changes the
// planner's state holds mu_, so concurrent calls take turns (run_commands() runs with the GIL
// released, and two cycles of one planner at once were undefined behaviour). The GIL and mu_
// never deadlock: a call holding the GIL only tries mu_, and waits for it with the GIL released
// (Guard); run_commands() takes mu_ after releasing the GIL. No Python code runs while mu_ is
// held (the Python objects of a call are made before it is taken or after it is let go), so a
// thread never waits for a mutex it holds. The robot, the leg count, the cycle time and the
// return time bound are the planner's model, fixed at construction: they are read without mu_.
class PyPlanner {
 public:
  PyPlanner(const Robot& robot, const py::object& gait, const std::string& rules,
            bool touchdown_from_contact, double touchdown_depth, double lift_tolerance,
            double max_acceleration, double max_yaw_acceleration, double max_swing_time,
            double hedge_fraction, double hedge_fraction_by_turns, double hedge_window,
            double slow_hedge_speed) {
    PlannerConfig c;
    c.robot = robot;
    c.gait = gait_from(gait, robot);
    c.rules = rules_from(rules);
    c.touchdown_from_contact = touchdown_from_contact;
    c.touchdown_depth = touchdown_depth;
    c.lift_tolerance = lift_tolerance;
    c.max_acceleration = max_acceleration;
    c.max_yaw_acceleration = max_yaw_acceleration;
    c.max_swing_time = max_swing_time;
    c.hedge_fraction = hedge_fraction;
    c.hedge_fraction_by_turns = hedge_fraction_by_turns;
    c.hedge_window = hedge_window;
    c.slow_hedge_speed = slow_hedge_speed;
    planner_ = std::make_unique<Planner>(c);
    names_ = std::make_shared<const std::vector<std::string>>(names_of(robot));
  }

  OutputView update(double v, double w, const std::optional<std::vector<bool>>& contact) {
    PlannerInput in;
    in.command = {v, w};
    if (contact) set_contact(in, *contact);
    OutputView o{PlannerOutput{}, names_};
    Guard g(mu_);
    planner_->update(in, o.out);
    return o;
  }

  // commands: N x 2 (v, w); contact: N x legs booleans or None
  py::dict run_commands(const py::array_t<double, py::array::c_style | py::array::forcecast>& cmd,
                        const std::optional<py::array_t<bool, py::array::c_style |
                                                                   py::array::forcecast>>& contact) {
    if (cmd.ndim() != 2 || cmd.shape(1) != 2) {
      throw py::value_error("commands: an N x 2 array of (v [m/s], w [rad/s]), got shape " +
                            shape_text(cmd));
    }
    const py::ssize_t n = cmd.shape(0);
    const int legs = planner_->leg_count();
    if (contact && (contact->ndim() != 2 || contact->shape(0) != n || contact->shape(1) != legs)) {
      throw py::value_error("contact: an N x " + std::to_string(legs) +
                            " array of flags (one row per command), got shape " +
                            shape_text(*contact));
    }
    const std::vector<py::ssize_t> n1{n}, n2{n, 2}, nl{n, legs}, nl3{n, legs, 3};
    py::array_t<double> limited(n2), scale(n1), foot(nl3), joints(nl3), lnorm(nl), tm(nl);
    py::array_t<std::int8_t> result(n1), phase(nl);
    py::array_t<std::int8_t> trigger(n1);
    const double* in = cmd.data();
    const bool* flags = contact ? contact->data() : nullptr;
    double* lim = limited.mutable_data();
    double* sc = scale.mutable_data();
    double* ft = foot.mutable_data();
    double* jt = joints.mutable_data();
    double* ln = lnorm.mutable_data();
    double* t = tm.mutable_data();
    std::int8_t* res = result.mutable_data();
    std::int8_t* ph = phase.mutable_data();
    std::int8_t* trg = trigger.mutable_data();
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mu_);  // let go before the GIL is taken back
      PlannerInput pi;
      PlannerOutput out;
      for (py::ssize_t k = 0; k < n; ++k) {
        pi.command = {in[2 * k], in[2 * k + 1]};
        if (flags) {
          for (int i = 0; i < legs; ++i) pi.contact[i] = flags[k * legs + i];
        }
        res[k] = static_cast<std::int8_t>(planner_->update(pi, out));
        lim[2 * k] = out.limited.v;
        lim[2 * k + 1] = out.limited.w;
        sc[k] = out.scale;
        trg[k] = static_cast<std::int8_t>(out.lift_trigger);
        for (int i = 0; i < legs; ++i) {
          const LegOutput& leg = out.legs[i];
          const py::ssize_t j = k * legs + i;
          ph[j] = static_cast<std::int8_t>(leg.phase);
          ft[3 * j] = leg.foot.x;
          ft[3 * j + 1] = leg.foot.y;
          ft[3 * j + 2] = leg.foot.z;
          for (int q = 0; q < 3; ++q) jt[3 * j + q] = leg.joints[q];
          const bool support = leg.phase == Phase::kSupport;
          ln[j] = support ? leg.normalized_position : kNaN;
          t[j] = support ? leg.time_to_limit : kNaN;
        }
      }
    }
    py::dict d;
    d["limited"] = limited;
    d["v"] = limited[py::make_tuple(py::slice(0, n, 1), 0)];
    d["w"] = limited[py::make_tuple(py::slice(0, n, 1), 1)];
    d["scale"] = scale;
    d["result"] = result;
    d["phase"] = phase;
    d["foot"] = foot;
    d["joints"] = joints;
    d["lnorm"] = lnorm;
    d["tm"] = tm;
    d["lift_trigger"] = trigger;
    return d;
  }

  PlannerState state() const {
    Guard g(mu_);
    return planner_->state();
  }
  void set_state(const PlannerState& s) {
    Guard g(mu_);
    planner_->set_state(s);
  }
  void request_gait(const py::object& gait) {
    GaitSpec spec = gait_from(gait, planner_->robot());  // Python and files: before mu_
    Guard g(mu_);
    planner_->request_gait(spec);
  }
  void reset() {
    Guard g(mu_);
    planner_->reset();
  }
  std::string gait_name() const {
    Guard g(mu_);
    return std::string(planner_->gait_name());
  }
  bool gait_change_pending() const {
    Guard g(mu_);
    return planner_->gait_change_pending();
  }
  // the model's, fixed at construction (no mu_)
  const Robot& robot() const { return planner_->robot(); }
  double cycle_time() const { return planner_->cycle_time(); }
  double return_time_bound() const { return planner_->return_time_bound(); }
  const std::vector<std::string>& leg_names() const { return *names_; }

 private:
  void set_contact(PlannerInput& in, const std::vector<bool>& contact) const {
    const int legs = planner_->leg_count();
    if (static_cast<int>(contact.size()) != legs) {
      throw py::value_error("contact: " + std::to_string(legs) + " flags, one per leg, not " +
                            std::to_string(contact.size()));
    }
    for (int i = 0; i < legs; ++i) in.contact[i] = contact[static_cast<std::size_t>(i)];
  }
  static std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }

  // mu_ for a call made with the GIL held: at once when it is free, else waited for with the GIL
  // released (and the GIL taken back once mu_ is held)
  class Guard {
   public:
    explicit Guard(std::mutex& m) : lock_(m, std::try_to_lock) {
      if (!lock_.owns_lock()) {
        py::gil_scoped_release release;
        lock_.lock();
      }
    }

   private:
    std::unique_lock<std::mutex> lock_;
  };

  std::unique_ptr<Planner> planner_;
  std::shared_ptr<const std::vector<std::string>> names_;
  mutable std::mutex mu_;  // the planner's state: one call at a time
};

// ---- a State's legs and returning legs as views: edited in place, the edit is the State's

// State.legs: the legs of one State (LegState objects that are the State's own, kept alive by it)
struct LegStatesView {
  py::object owner;  // the State
  PlannerState* state;

  std::size_t index(py::ssize_t i) const {
    const py::ssize_t n = state->leg_count;
    // from the end for a negative index, as a list; the message names the index as given
    const py::ssize_t k = i < 0 ? i + n : i;
    if (k < 0 || k >= n) throw py::index_error("legs: no leg " + std::to_string(i));
    return static_cast<std::size_t>(k);
  }
  py::object get(py::ssize_t i) const {
    return py::cast(&state->legs[index(i)], py::return_value_policy::reference_internal, owner);
  }
  py::list list() const {
    py::list l;
    for (int i = 0; i < state->leg_count; ++i) l.append(get(i));
    return l;
  }
};

// State.returning: the legs of the return in progress by index, ascending (a set of legs)
struct ReturningView {
  py::object owner;  // the State
  PlannerState* state;

  int check(int i) const {
    if (i < 0 || i >= state->leg_count) {
      throw py::value_error("returning: no leg " + std::to_string(i));
    }
    return i;
  }
  std::vector<int> legs() const {
    std::vector<int> out;
    for (int i = 0; i < state->leg_count; ++i) {
      if (has_leg(state->returning, i)) out.push_back(i);
    }
    return out;
  }
  void set(const std::vector<int>& legs) const {
    LegMask m = 0;
    for (int i : legs) m |= leg_bit(check(i));
    state->returning = m;
  }
};

// ---- logs: log.csv as a dict of NumPy arrays by column, cell for cell

bool text_column(const std::string& c) {
  return c == "gait" || c == "lifted" || c == "lift_by" || c == "lift_why" ||
         (c.size() > 6 && c.compare(c.size() - 6, 6, "_phase") == 0);
}

double cell_number(const std::string& s) {
  if (s.empty()) return kNaN;
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return kNaN;
  double x = kNaN;
  std::from_chars(s.data(), s.data() + s.size(), x);
  return x;
}

// log.csv's columns, line by line: numbers as doubles, a text column's cells as indices into its
// distinct values (a few: phases, gaits, leg names), so that a run's columns take about 8 bytes a
// cell. It needs no GIL until dict(): a run feeds it as a sink with the GIL released.
class LogColumns final : public RunSink {
 public:
  // one line of log.csv: the header first, then the rows
  void add_line(std::string_view line) {
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
    if (line.empty()) return;
    const bool first = header_.empty();
    std::size_t k = 0, a = 0;
    while (true) {
      const std::size_t b = std::min(line.find(',', a), line.size());
      cell_.assign(line.substr(a, b - a));
      if (first) {
        header_.push_back(cell_);
        if (text_column(cell_)) {
          slot_.push_back(-1 - static_cast<int>(texts_.size()));
          texts_.emplace_back();
        } else {
          slot_.push_back(static_cast<int>(numbers_.size()));
          numbers_.emplace_back();
        }
      } else if (k < slot_.size()) {
        if (slot_[k] >= 0) {
          numbers_[static_cast<std::size_t>(slot_[k])].push_back(cell_number(cell_));
        } else {
          texts_[static_cast<std::size_t>(-1 - slot_[k])].add(cell_);
        }
      }
      ++k;
      if (b >= line.size()) break;
      a = b + 1;
    }
  }
  // a cycle of a run, as `pedgait run` writes it to log.csv
  void add(const RunLog& run, const CycleRecord& r) override {
    if (header_.empty()) add_line(log_header(run));
    line_.clear();
    append_log_row(line_, run, r);
    add_line(line_);
  }
  bool has_header() const { return !header_.empty(); }

  // the columns as NumPy arrays; each column's own copy is freed once copied (the peak is the
  // arrays and one column)
  py::dict dict() {
    py::module_ np = py::module_::import("numpy");
    py::dict d;
    for (std::size_t k = 0; k < header_.size(); ++k) {
      if (slot_[k] >= 0) {
        std::vector<double>& col = numbers_[static_cast<std::size_t>(slot_[k])];
        py::array_t<double> arr(static_cast<py::ssize_t>(col.size()));
        std::copy(col.begin(), col.end(), arr.mutable_data());
        d[py::str(header_[k])] = arr;
        std::vector<double>().swap(col);
      } else {
        TextColumn& col = texts_[static_cast<std::size_t>(-1 - slot_[k])];
        // the distinct values as an array, taken by index: no Python string per cell
        py::list values;
        for (const std::string& v : col.values) values.append(py::str(v));
        py::array_t<std::int64_t> index(static_cast<py::ssize_t>(col.cells.size()));
        std::copy(col.cells.begin(), col.cells.end(), index.mutable_data());
        std::vector<std::uint32_t>().swap(col.cells);
        d[py::str(header_[k])] =
            np.attr("array")(values, "dtype"_a = "str").attr("take")(index);
      }
    }
    return d;
  }

 private:
  struct TextColumn {
    std::vector<std::string> values;  // distinct, in order of first sight
    std::vector<std::uint32_t> cells;
    void add(const std::string& v) {
      // the last value is the likely one (a phase lasts many cycles)
      if (!cells.empty() && values[cells.back()] == v) {
        cells.push_back(cells.back());
        return;
      }
      const auto at = static_cast<std::size_t>(std::find(values.begin(), values.end(), v) -
                                               values.begin());
      if (at == values.size()) values.push_back(v);
      cells.push_back(static_cast<std::uint32_t>(at));
    }
  };
  std::vector<std::string> header_;
  std::vector<std::vector<double>> numbers_;
  std::vector<TextColumn> texts_;
  std::vector<int> slot_;  // per column: index into numbers_ (>= 0) or texts_ (-1 - k)
  std::string cell_, line_;
};


py::dict read_log(const std::string& path) {
  namespace fs = std::filesystem;
  std::string file = path;
  if (fs::is_directory(path)) file = (fs::path(path) / "log.csv").string();
  (void)check_log_csv(file);  // the reader's checks (InputError naming file, line and column),
                              // in constant memory
  LogColumns columns;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) columns.add_line(line);
  return columns.dict();
}

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(cli::dump_json(j));
}

struct PyRun {
  py::dict log;
  py::object summary;
  std::string gait, scenario, simulator;
  py::object dir;
};

// paths are str or os.PathLike (std::filesystem::path's caster), names str
PyRun run(const std::optional<std::filesystem::path>& gait, const std::filesystem::path& scenario,
          const std::string& sim, const std::optional<std::filesystem::path>& robot,
          const std::string& rules, const std::optional<std::filesystem::path>& out, bool figures,
          const std::string& terrain, const py::object& seed, double bump_height,
          const std::optional<double>& max_acceleration,
          const std::optional<double>& max_yaw_acceleration) {
  // an empty path would mean the default without a word (the command line refuses it too)
  for (const auto& [name, path, none] :
       {std::tuple{"gait", &gait, "the scenario's gait"}, std::tuple{"robot", &robot, "the scenario's robot, else Chariot III"},
        std::tuple{"out", &out, "the run stays in memory"}}) {
    if (*path && (*path)->empty()) {
      throw ConfigError(name, std::string("must not be empty (None: ") + none + ")");
    }
  }
  if (scenario.empty()) throw ConfigError("scenario", "must not be empty");
  cli::RunRequest rq;
  rq.gait = gait ? gait->string() : "";
  rq.scenario = scenario.string();
  rq.robot = robot ? robot->string() : "";
  rq.simulator = sim;
  rq.quiet = true;
  rq.figures = figures;
  rq.options.rules = rules_from(rules);
  rq.options.terrain = terrain;
  // rough ground only for a simulator that reads --terrain (the command line refuses the flag
  // for the others, and so does Bench)
  const cli::SimulatorInfo& info = cli::require_simulator(sim);
  if (terrain != "flat" &&
      std::find(info.options.begin(), info.options.end(), "--terrain") == info.options.end()) {
    throw ConfigError("terrain", "applies to a simulator with terrain (sim='ode'), not to '" +
                                     sim + "'");
  }
  rq.options.seed = whole_number<std::uint64_t>(seed, "seed");
  rq.options.bump_height = bump_height;
  // the keywords in the command line's ranges, checked with them (check_run_options)
  rq.options.max_acceleration = max_acceleration;
  rq.options.max_yaw_acceleration = max_yaw_acceleration;
  rq.acceleration_bounds_given = max_acceleration.has_value() || max_yaw_acceleration.has_value();
  // the log's columns as the run goes: the run keeps no rows (about 8 bytes a cell, not the
  // cycle's record and its text)
  LogColumns columns;
  rq.keep_rows = false;
  rq.also = &columns;
  cli::RunOutcome o;
  {
    py::gil_scoped_release release;
    if (out) {
      rq.out = *out;
      o = cli::execute_run(rq);
    } else {
      o = cli::simulate_run(rq);
    }
  }
  if (!columns.has_header()) columns.add_line(log_header(o.log));
  PyRun r;
  r.log = columns.dict();
  r.summary = json_to_python(o.summary);
  r.gait = o.log.gait;
  r.scenario = o.log.scenario;
  r.simulator = o.log.simulator;
  r.dir = out ? py::object(py::str(out->string())) : py::object(py::none());
  return r;
}

#ifdef PEDGAIT_HAVE_BASELINES
// `pedgait bench-gaits` in pieces, for sweeps over processes or machines: the same options give
// the same plan of jobs in every process, a job's result travels as a dict (pickle), and the
// table is pooled from the results in the plan's order.
class PyBench {
 public:
  // the world of the physics simulation, as bench-gaits' flags
  struct World {
    std::string sim = "kinematic", terrain = "flat";
    std::uint64_t terrain_seed = 1;
    int terrain_seeds = 1;
    double bump_height = 0.03;
    int solver_iterations = 10;
  };

  PyBench(const std::optional<std::vector<std::string>>& gaits, int count, std::uint64_t seed,
          double duration, const std::string& rules, const std::optional<std::string>& robot,
          const std::optional<std::string>& scenarios, bool paper_scenarios, World world)
      : gaits_(gaits), count_(count), seed_(seed), duration_(duration), rules_(rules),
        robot_(robot), scenarios_(scenarios), paper_scenarios_(paper_scenarios),
        world_(std::move(world)) {
    if (rules != "both" && rules != "improved" && rules != "paper") {
      raise_config("rules: both, improved or paper, not '" + rules + "'", "", 0, "rules");
    }
    // the ranges of bench-gaits' flags are checked by bench_options: a bench is planned whole
    // when it is made
    if (world_.sim != "ode" && (world_.terrain != "flat" || world_.terrain_seeds != 1)) {
      raise_config("terrain, terrain_seeds: apply to sim='ode' only, not to '" + world_.sim + "'",
                   "", 0, "sim");
    }
    cli::BenchRequest rq;
    rq.simulator = world_.sim;
    rq.world.terrain = world_.terrain;
    rq.world.seed = world_.terrain_seed;
    rq.world.bump_height = world_.bump_height;
    rq.world.solver_iterations = world_.solver_iterations;
    rq.terrain_seeds = world_.terrain_seeds;
    rq.count = count;
    rq.seed = seed;
    rq.duration = duration;
    rq.rules = rules;
    rq.robot = robot.value_or("");
    rq.scenarios = scenarios.value_or("");
    // an empty list would mean every gait, as None does: refused (the command line's --gaits
    // takes one name at least)
    if (gaits && gaits->empty()) {
      throw ConfigError("gaits", "must name at least one gait (None: every gait)");
    }
    if (gaits) rq.gaits = *gaits;
    options_ = cli::bench_options(rq);
    if (!paper_scenarios) options_.scenarios.clear();
    plan_ = baselines::plan_bench(options_);
  }

  std::size_t job_count() const { return plan_.jobs.size(); }
  // job j of the plan; an IndexError naming the range for any other
  const baselines::BenchJob& job_at(const py::object& arg) const {
    const py::int_ j = index_arg(arg, "j");
    const py::int_ jobs(plan_.jobs.size());
    if (int_below(j, py::int_(0)) || !int_below(j, jobs)) {
      throw py::index_error("job " + int_text(j) + ": the bench has " +
                            std::to_string(plan_.jobs.size()) + " jobs (0 to job_count - 1)");
    }
    return plan_.jobs[j.cast<std::size_t>()];
  }
  const std::vector<std::string>& gaits() const { return options_.gaits; }
  // (gait row, set name, scenario name) of a job
  std::tuple<std::string, std::string, std::string> job(const py::object& j) const {
    const baselines::BenchJob& b = job_at(j);
    const Scenario& sc = plan_.sets[static_cast<std::size_t>(b.set)][static_cast<std::size_t>(b.scenario)];
    return {options_.gaits[static_cast<std::size_t>(b.gait)], b.set == 0 ? "random" : sc.name,
            sc.name};
  }
  // the terrain seed of a job
  std::uint64_t job_terrain_seed(const py::object& j) const {
    return options_.terrain_seed + static_cast<std::uint64_t>(job_at(j).terrain);
  }
  baselines::RunSummary run_job(const py::object& j) const {
    const auto k = static_cast<std::size_t>(&job_at(j) - plan_.jobs.data());
    py::gil_scoped_release release;
    return baselines::run_bench_job(options_, plan_, k);
  }
  std::string markdown(const std::vector<baselines::RunSummary>& results) const {
    std::ostringstream out;
    baselines::write_bench_markdown(out, baselines::pool_bench(options_, plan_, results));
    return out.str();
  }
  std::string csv(const std::vector<baselines::RunSummary>& results) const {
    std::ostringstream out;
    baselines::write_bench_csv(out, baselines::pool_bench(options_, plan_, results));
    return out.str();
  }
  py::tuple args() const {
    return py::make_tuple(gaits_, count_, seed_, duration_, rules_, robot_, scenarios_,
                          paper_scenarios_, world_.sim, world_.terrain, world_.terrain_seed,
                          world_.terrain_seeds, world_.bump_height, world_.solver_iterations);
  }

 private:
  std::optional<std::vector<std::string>> gaits_;
  int count_;
  std::uint64_t seed_;
  double duration_;
  std::string rules_;
  std::optional<std::string> robot_, scenarios_;
  bool paper_scenarios_;
  World world_;
  baselines::BenchOptions options_;
  baselines::BenchPlan plan_;
};

// a job's result as plain numbers (pickle, Dask)
py::dict summary_state(const baselines::RunSummary& r) {
  py::dict d;
  d["duration"] = r.duration;
  d["cmd_speed"] = r.cmd_speed;
  d["speed"] = r.speed;
  d["cmd_yaw"] = r.cmd_yaw;
  d["yaw"] = r.yaw;
  d["changes"] = r.response.changes;
  d["answered"] = r.response.answered;
  d["delay_sum"] = r.response.delay_sum;
  d["max_delay"] = r.response.max_delay;
  d["stall_time"] = r.stall_time;
  d["stops"] = r.stops;
  d["stop_time"] = r.stop_time;
  d["spikes"] = r.spikes;
  d["limit_hits"] = r.limit_hits;
  d["workspace_violations"] = r.workspace_violations;
  d["incomplete_returns"] = r.incomplete_returns;
  d["longest_return"] = r.longest_return;
  d["air_time"] = r.air_time;
  d["min_stability_margin"] = r.min_stability_margin;
  d["lifts"] = r.lifts;
  d["distance"] = r.distance;
  d["stride_sum"] = r.stride.stride_sum;
  d["stroke_sum"] = r.stride.stroke_sum;
  d["stances"] = r.stride.stances;
  d["problems"] = r.problems;
  d["max_tilt"] = r.max_tilt;
  d["max_slip"] = r.max_slip;
  return d;
}

baselines::RunSummary summary_from(const py::dict& d) {
  baselines::RunSummary r;
  const auto f = [&](const char* k) { return d[k].cast<double>(); };
  const auto i = [&](const char* k) { return d[k].cast<int>(); };
  r.duration = f("duration");
  r.cmd_speed = f("cmd_speed");
  r.speed = f("speed");
  r.cmd_yaw = f("cmd_yaw");
  r.yaw = f("yaw");
  r.response.changes = i("changes");
  r.response.answered = i("answered");
  r.response.delay_sum = f("delay_sum");
  r.response.max_delay = f("max_delay");
  r.stall_time = f("stall_time");
  r.stops = i("stops");
  r.stop_time = f("stop_time");
  r.spikes = i("spikes");
  r.limit_hits = i("limit_hits");
  r.workspace_violations = i("workspace_violations");
  r.incomplete_returns = i("incomplete_returns");
  r.longest_return = f("longest_return");
  r.air_time = f("air_time");
  r.min_stability_margin = f("min_stability_margin");
  r.lifts = i("lifts");
  r.distance = f("distance");
  r.stride.stride_sum = f("stride_sum");
  r.stride.stroke_sum = f("stroke_sum");
  r.stride.stances = i("stances");
  r.problems = i("problems");
  r.max_tilt = f("max_tilt");
  r.max_slip = f("max_slip");
  return r;
}
#endif

std::tuple<double, double> tuple2(Vec2 p) {
  return {p.x, p.y};
}
std::tuple<double, double, double> tuple3(Vec3 p) {
  return {p.x, p.y, p.z};
}

}  // namespace

PYBIND11_MODULE(_pedgait, m) {
  m.doc() =
      "pedgait: real-time gait planning of leg-wheel robots with the predictive event-driven "
      "method (docs/python.md).";
  m.attr("__version__") = PEDGAIT_VERSION;
  m.attr("PHASES") = py::make_tuple("support", "lifting", "swinging", "placing");
  m.attr("JOINTS") = py::make_tuple(kJointNames[0], kJointNames[1], kJointNames[2]);

  static py::exception<ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  config_error.doc() =
      "Bad input (a robot, gait or scenario file, a planner option, a state): the message names "
      "the file, line and field as the command line does; also as .file, .line and .field.";
  g_config_error = config_error.ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_config(e.what(), e.file(), e.line(), e.field());
    } catch (const ConfigError& e) {
      raise_config(e.what(), "", 0, e.field());
    } catch (const cli::OptionError& e) {
      // an option of run() or Bench named by its keyword, as the command line names its flag
      raise_config(e.keyword_message(), "", 0, e.keyword());
    } catch (const py::error_already_set&) {
      throw;
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const std::exception& e) {
      // pybind11 would give a RuntimeError with no text for a message that is not UTF-8 (a path
      // named so): its bytes escaped instead; a UTF-8 one goes on to pybind11's translation
      const std::string_view what = e.what();
      PyObject* text = decode_utf8(what, "strict");
      if (text) {
        Py_DECREF(text);
        throw;
      }
      PyErr_Clear();
      text = decode_utf8(what, "backslashreplace");
      if (!text) throw;
      PyErr_SetObject(PyExc_RuntimeError, text);
      Py_DECREF(text);
    }
  });

  py::enum_<Result>(m, "Result", "The result code of a planner cycle.")
      .value("OK", Result::kOk)
      .value("NON_FINITE_COMMAND", Result::kNonFiniteCommand,
             "the command had a NaN or infinity: the cycle was not executed");

  py::class_<Robot>(m, "Robot", "A leg-wheel robot (robots/*.yaml, docs/robots.md).")
      .def_readonly("name", &Robot::name)
      .def_property_readonly("leg_count", &Robot::leg_count)
      .def_property_readonly("leg_names", &Robot::leg_names, "the legs in the robot's order")
      .def_property_readonly("wheel_count", &Robot::wheel_count)
      .def_readonly("cycle_time", &Robot::cycle_time, "planner cycle [s]")
      .def_readonly("max_speed", &Robot::max_speed, "[m/s]")
      .def_readonly("max_yaw_rate", &Robot::max_yaw_rate, "[rad/s]")
      .def("__repr__", [](const Robot& r) {
        return "<pedgait.Robot " + r.name + ", " + std::to_string(r.leg_count()) + " legs>";
      });
  m.def("chariot3", &chariot3, "The built-in Chariot III (four legs, two wheels).");
  m.def(
      "load_robot",
      [](const std::filesystem::path& path) { return load_robot_yaml(path.string()); }, "path"_a,
      "A robot from a YAML file; ConfigError names the file, line and field.");

  py::class_<GaitSpec>(m, "Gait", "A gait of a robot: a built-in name or a gait file.")
      .def_readonly("name", &GaitSpec::name)
      .def_readonly("free", &GaitSpec::free, "the free gait (algorithm.md §16)")
      .def_readonly("leg_count", &GaitSpec::leg_count)
      .def_readonly("group_count", &GaitSpec::group_count)
      .def_readonly("max_returning", &GaitSpec::max_returning)
      .def_readonly("min_stability_margin", &GaitSpec::min_stability_margin, "[m]")
      .def_property_readonly(
          "groups",
          [](const GaitSpec& g) {
            std::vector<std::vector<int>> out(static_cast<std::size_t>(g.group_count));
            for (int i = 0; i < g.leg_count; ++i) {
              out[static_cast<std::size_t>(g.group_of_leg[i])].push_back(i);
            }
            return out;
          },
          "the legs of each group, by index")
      .def("__repr__", [](const GaitSpec& g) { return "<pedgait.Gait " + g.name + ">"; });
  m.def(
      "gait",
      [](const std::filesystem::path& name, const Robot& robot) {
        return resolve_gait(name.string(), robot);
      },
      "name"_a, "robot"_a,
      "A built-in gait of the robot by name (creep, trot, pace, free; tripod, wave for six legs) "
      "or a gait file.");
  m.def("builtin_gaits", &builtin_gait_names, "robot"_a, "The built-in gait names of a robot.");

  py::class_<LegView>(m, "LegOutput", "One leg in one cycle.")
      .def_readonly("name", &LegView::name)
      .def_property_readonly("phase", [](const LegView& l) { return phase_name(l.leg.phase); },
                             "support, lifting, swinging or placing")
      .def_property_readonly("foot", [](const LegView& l) { return tuple3(l.leg.foot); },
                             "foot target (x, y, z), body frame, z above the ground [m]")
      .def_property_readonly(
          "joints",
          [](const LegView& l) {
            return std::make_tuple(l.leg.joints[0], l.leg.joints[1], l.leg.joints[2]);
          },
          "joint angles of the foot target [rad]")
      .def_property_readonly(
          "joint_names",
          [](const LegView& l) {
            return std::make_tuple(l.name + "_" + kJointNames[0], l.name + "_" + kJointNames[1],
                                   l.name + "_" + kJointNames[2]);
          },
          "the joints' names, as in log.csv, the URDF and the MCAP: NAME_hip_yaw, ...")
      .def_property_readonly("joints_reachable",
                             [](const LegView& l) { return l.leg.joints_reachable; })
      .def_property_readonly("time_to_limit", [](const LegView& l) { return l.leg.time_to_limit; },
                             "t_m [s] (support; inf without a limit)")
      .def_property_readonly("lnorm", [](const LegView& l) { return l.leg.normalized_position; },
                             "l / l_max (support)")
      .def_property_readonly("l", [](const LegView& l) { return l.leg.l; }, "[m]")
      .def_property_readonly("l_max", [](const LegView& l) { return l.leg.l_max; }, "[m]")
      .def_property_readonly("crt", [](const LegView& l) { return l.leg.swing_speed_factor; },
                             "C_rt of the current or last return, eq. (14)")
      .def_property_readonly("target", [](const LegView& l) {
        return tuple2(l.leg.target_landing_point);
      }, "target landing point x_d, body frame [m]")
      .def_property_readonly("events", [](const LegView& l) { return events_of(l.leg.events); },
                             "this cycle's events: lift, swing, place, touchdown, ...")
      .def("__repr__", [](const LegView& l) {
        return "<pedgait.LegOutput " + l.name + " " + phase_name(l.leg.phase) + ">";
      });

  py::class_<OutputView>(m, "Output", "The planner's output of one cycle.")
      .def_property_readonly("result", [](const OutputView& o) { return o.out.result; })
      .def_property_readonly(
          "limited", [](const OutputView& o) { return std::make_tuple(o.out.limited.v, o.out.limited.w); },
          "the limited twist (v [m/s], w [rad/s]) executed in the cycle")
      .def_property_readonly("scale", [](const OutputView& o) { return o.out.scale; })
      .def_property_readonly("limit_reason",
                             [](const OutputView& o) { return limit_reason_text(o.out.limit_reason); })
      .def_property_readonly("limiting_leg",
                             [](const OutputView& o) { return o.leg_name(o.out.limiting_leg); })
      .def_property_readonly("lift_by",
                             [](const OutputView& o) { return o.leg_name(o.out.lift_trigger); },
                             "the leg whose prediction set this cycle's lift off, or None")
      .def_property_readonly("lift_why",
                             [](const OutputView& o) {
                               return o.out.lift_reason == LiftReason::kNone
                                          ? py::object(py::none())
                                          : py::object(py::str(lift_reason_name(o.out.lift_reason)));
                             },
                             "the rule: chain, first_in_line, at_limit, may_not_wait, idle, make_room")
      .def_property_readonly("gait_changed", [](const OutputView& o) { return o.out.gait_changed; })
      .def_property_readonly(
          "legs",
          [](const OutputView& o) {
            std::vector<LegView> legs;
            for (int i = 0; i < o.out.leg_count; ++i) {
              legs.push_back({o.out.legs[i], (*o.names)[static_cast<std::size_t>(i)]});
            }
            return legs;
          },
          "the legs in the robot's order");

  py::class_<PlannerLegState>(m, "LegState", "One leg of a planner state.")
      .def(py::init<>())
      .def_property(
          "phase", [](const PlannerLegState& s) { return phase_name(s.phase); },
          [](PlannerLegState& s, const std::string& p) { s.phase = phase_from(p); })
      .def_property(
          "foot", [](const PlannerLegState& s) { return tuple2(s.foot); },
          [](PlannerLegState& s, std::tuple<double, double> p) {
            s.foot = {std::get<0>(p), std::get<1>(p)};
          },
          "horizontal foot position, body frame [m]")
      .def_readwrite("height", &PlannerLegState::height)
      .def_readwrite("swing_speed_factor", &PlannerLegState::swing_speed_factor)
      .def_readwrite("swing_elapsed", &PlannerLegState::swing_elapsed)
      .def_readwrite("lifted_again", &PlannerLegState::lifted_again,
                     "the free gait: this return went back up from placing (once in a return)")
      .def_readonly("has_trajectory", &PlannerLegState::has_trajectory,
                    "the support foot's trajectory as the planner carries it is part of the state")
      .def_readwrite("put_down_short", &PlannerLegState::put_down_short,
                     "the free gait: put down short of its target on purpose since the direction "
                     "last turned")
      .def("__repr__", [](const PlannerLegState& s) {
        std::ostringstream o;
        o << "<pedgait.LegState " << phase_name(s.phase) << " foot=(" << s.foot.x << ", "
          << s.foot.y << ") height=" << s.height << ">";
        return o.str();
      });

  py::class_<LegStatesView>(m, "LegStates",
                            "State.legs: the State's own legs; an edit (legs[i].height = h, "
                            "legs[i] = LegState) changes the State.")
      .def("__len__", [](const LegStatesView& v) { return v.state->leg_count; })
      .def("__getitem__", &LegStatesView::get, "i"_a)
      .def(
          "__setitem__",
          [](const LegStatesView& v, py::ssize_t i, const PlannerLegState& leg) {
            v.state->legs[v.index(i)] = leg;
          },
          "i"_a, "leg"_a)
      .def("__iter__", [](const LegStatesView& v) { return py::iter(v.list()); })
      .def("__repr__", [](const LegStatesView& v) { return py::repr(v.list()); });

  py::class_<ReturningView>(m, "ReturningLegs",
                            "State.returning: the legs of the return in progress by index, "
                            "ascending; append, remove, extend and clear change the State.")
      .def("__len__", [](const ReturningView& v) { return v.legs().size(); })
      .def("__getitem__",
           [](const ReturningView& v, py::ssize_t i) -> py::object {
             return py::cast(v.legs())[py::int_(i)];  // a list's indices: IndexError, -1
           })
      .def("__iter__", [](const ReturningView& v) { return py::iter(py::cast(v.legs())); })
      .def("__contains__",
           [](const ReturningView& v, int i) {
             return i >= 0 && i < v.state->leg_count && has_leg(v.state->returning, i);
           })
      .def("__contains__", [](const ReturningView&, const py::object&) { return false; })
      .def("__eq__",
           [](const ReturningView& v, const py::object& other) {
             py::object mine = py::cast(v.legs());
             if (py::isinstance<ReturningView>(other)) {
               return mine.equal(py::cast(other.cast<const ReturningView&>().legs()));
             }
             return mine.equal(other);  // as the list of the legs
           })
      .def("__repr__", [](const ReturningView& v) { return py::repr(py::cast(v.legs())); })
      .def(
          "append",
          [](const ReturningView& v, int i) { v.state->returning |= leg_bit(v.check(i)); },
          "leg"_a, "Adds a leg (by index) to the return.")
      .def(
          "remove",
          [](const ReturningView& v, int i) {
            if (i < 0 || i >= v.state->leg_count || !has_leg(v.state->returning, i)) {
              throw py::value_error("returning.remove(" + std::to_string(i) +
                                    "): the leg is not returning");
            }
            v.state->returning &= static_cast<LegMask>(~leg_bit(i));
          },
          "leg"_a)
      .def(
          "extend",
          [](const ReturningView& v, const std::vector<int>& legs) {
            std::vector<int> all = v.legs();
            all.insert(all.end(), legs.begin(), legs.end());
            v.set(all);
          },
          "legs"_a)
      .def("clear", [](const ReturningView& v) { v.state->returning = 0; });

  py::class_<PlannerState>(m, "State",
                           "Everything update() changes, as plain data: Planner.state(), "
                           "Planner.set_state(). Its legs and returning legs are edited in place.")
      .def_readonly("leg_count", &PlannerState::leg_count)
      .def_property(
          "legs",
          [](const py::object& self) {
            return LegStatesView{self, &self.cast<PlannerState&>()};
          },
          [](PlannerState& s, const std::vector<PlannerLegState>& legs) {
            if (static_cast<int>(legs.size()) != s.leg_count) {
              throw py::value_error("legs: " + std::to_string(s.leg_count) + " entries, not " +
                                    std::to_string(legs.size()));
            }
            std::copy(legs.begin(), legs.end(), s.legs.begin());
          },
          "the legs in the robot's order, the State's own (LegStates)")
      .def_property(
          "returning",
          [](const py::object& self) {
            return ReturningView{self, &self.cast<PlannerState&>()};
          },
          [](PlannerState& s, const std::vector<int>& legs) {
            ReturningView{py::none(), &s}.set(legs);
          },
          "the legs of the return in progress, by index (ReturningLegs)")
      .def_readwrite("lift_pending", &PlannerState::lift_pending)
      .def_readwrite("swing_elapsed", &PlannerState::swing_elapsed)
      .def_readwrite("hedge_left", &PlannerState::hedge_left)
      .def_readwrite("since_turn", &PlannerState::since_turn)
      .def_property_readonly("executed", [](const PlannerState& s) {
        return std::make_tuple(s.executed.v, s.executed.w);
      });

  py::class_<PyPlanner>(m, "Planner",
                        "The PEDM planner of a robot and gait; update() once per cycle. Threads "
                        "may share one: its calls take turns (waiting with the GIL released).")
      .def(py::init<const Robot&, const py::object&, const std::string&, bool, double, double,
                    double, double, double, double, double, double, double>(),
           "robot"_a, "gait"_a, py::kw_only(), "rules"_a = "improved",
           "touchdown_from_contact"_a = false, "touchdown_depth"_a = 0.03,
           "lift_tolerance"_a = 1e-7, "max_acceleration"_a = 0.0, "max_yaw_acceleration"_a = 0.0,
           "max_swing_time"_a = 0.0, "hedge_fraction"_a = 0.25,
           "hedge_fraction_by_turns"_a = 0.15, "hedge_window"_a = 6.0,
           "slow_hedge_speed"_a = 0.15,
           "gait: a Gait or a name/file; the options are PlannerConfig's (ConfigError when bad).")
      .def("update", &PyPlanner::update, "v"_a, "w"_a, "contact"_a = py::none(),
           "One cycle at the command (v [m/s], w [rad/s]); contact: one flag per leg "
           "(touchdown_from_contact). A non-finite command returns Result.NON_FINITE_COMMAND.")
      .def("run_commands", &PyPlanner::run_commands, py::arg("commands").none(false),
           "contact"_a = py::none(),
           "One cycle per row of an N x 2 array of commands, the GIL released: a dict of arrays "
           "(limited N x 2, v, w, scale, result, phase N x legs as indices into PHASES, foot and "
           "joints N x legs x 3, lnorm and tm N x legs, NaN in the air, lift_trigger).")
      .def("state", &PyPlanner::state)
      .def("set_state", &PyPlanner::set_state, "state"_a,
           "Start from a state; ConfigError names the field of a state the planner cannot be in.")
      .def("request_gait", &PyPlanner::request_gait, "gait"_a,
           "Another gait (a Gait, a name or a gait file), taking effect once no leg is in the "
           "air (algorithm.md §14).")
      .def("reset", &PyPlanner::reset)
      .def_property_readonly("gait_name", &PyPlanner::gait_name)
      .def_property_readonly("gait_change_pending", &PyPlanner::gait_change_pending)
      .def_property_readonly("robot", [](const PyPlanner& p) { return p.robot(); })
      .def_property_readonly("leg_names", &PyPlanner::leg_names)
      .def_property_readonly("cycle_time", &PyPlanner::cycle_time)
      .def_property_readonly("return_time_bound", &PyPlanner::return_time_bound);

  py::class_<PyRun>(m, "Run", "A simulated run: its log by column and its summary.")
      .def_readonly("log", &PyRun::log, "log.csv as a dict of NumPy arrays by column")
      .def_readonly("summary", &PyRun::summary, "summary.json as a dict")
      .def_readonly("gait", &PyRun::gait)
      .def_readonly("scenario", &PyRun::scenario)
      .def_readonly("simulator", &PyRun::simulator)
      .def_readonly("dir", &PyRun::dir, "the output folder, or None for a run in memory");
  m.def("run", &run, py::kw_only(), "gait"_a = py::none(), "scenario"_a, "sim"_a = "kinematic",
        "robot"_a = py::none(), "rules"_a = "improved", "out"_a = py::none(), "figures"_a = true,
        "terrain"_a = "flat", "seed"_a = 1, "bump_height"_a = 0.03,
        "max_acceleration"_a = py::none(), "max_yaw_acceleration"_a = py::none(),
        "A run as `pedgait run` makes it (the GIL released): with out, the folder is written too "
        "(log.csv, summary.json, figures, view.html).");
#ifdef PEDGAIT_HAVE_BASELINES
  py::class_<baselines::RunSummary>(m, "JobResult",
                                    "The numbers of one run that the benchmark's table pools.")
      .def_property_readonly("distance", [](const baselines::RunSummary& r) { return r.distance; })
      .def_property_readonly("stops", [](const baselines::RunSummary& r) { return r.stops; })
      .def_property_readonly("spikes", [](const baselines::RunSummary& r) { return r.spikes; })
      .def("as_dict", &summary_state)
      .def(py::pickle([](const baselines::RunSummary& r) { return summary_state(r); },
                      [](const py::dict& d) { return summary_from(d); }));
  py::class_<PyBench>(m, "Bench",
                      "`pedgait bench-gaits` in pieces: the same options make the same jobs in "
                      "every process; run_job(j) runs one, markdown(results) pools the table.")
      .def(py::init([](const std::optional<std::vector<std::string>>& gaits,
                       const py::object& count, const py::object& seed, double duration,
                       const std::string& rules, const std::optional<std::string>& robot,
                       const std::optional<std::string>& scenarios, bool paper_scenarios,
                       const std::string& sim, const std::string& terrain,
                       const py::object& terrain_seed, const py::object& terrain_seeds,
                       double bump_height, const py::object& solver_iterations) {
             return PyBench(
                 gaits, whole_number<int>(count, "count", &cli::kCountRange),
                 whole_number<std::uint64_t>(seed, "seed"), duration, rules, robot, scenarios,
                 paper_scenarios,
                 {sim, terrain, whole_number<std::uint64_t>(terrain_seed, "terrain_seed"),
                  whole_number<int>(terrain_seeds, "terrain_seeds", &cli::kTerrainSeedsRange),
                  bump_height,
                  whole_number<int>(solver_iterations, "solver_iterations",
                                    &cli::kSolverIterationsRange)});
           }),
           py::kw_only(), "gaits"_a = py::none(), "count"_a = 100, "seed"_a = 1,
           "duration"_a = 60.0, "rules"_a = "both", "robot"_a = py::none(),
           "scenarios"_a = py::none(), "paper_scenarios"_a = true, "sim"_a = "kinematic",
           "terrain"_a = "flat", "terrain_seed"_a = 1, "terrain_seeds"_a = 1,
           "bump_height"_a = 0.03, "solver_iterations"_a = 10)
      .def_property_readonly("job_count", &PyBench::job_count)
      .def_property_readonly("gaits", &PyBench::gaits, "the table's rows, in order")
      .def("job", &PyBench::job, "j"_a, "(gait row, set, scenario) of job j")
      .def("job_terrain_seed", &PyBench::job_terrain_seed, "j"_a, "the terrain seed of job j")
      .def("run_job", &PyBench::run_job, "j"_a, "Runs job j (the GIL released).")
      .def("markdown", &PyBench::markdown, "results"_a,
           "The table of bench-gaits from the results of every job, in job order.")
      .def("csv", &PyBench::csv, "results"_a)
      .def(py::pickle([](const PyBench& b) { return b.args(); },
                      [](const py::tuple& t) {
                        return PyBench(t[0].cast<std::optional<std::vector<std::string>>>(),
                                       t[1].cast<int>(), t[2].cast<std::uint64_t>(),
                                       t[3].cast<double>(), t[4].cast<std::string>(),
                                       t[5].cast<std::optional<std::string>>(),
                                       t[6].cast<std::optional<std::string>>(), t[7].cast<bool>(),
                                       {t[8].cast<std::string>(), t[9].cast<std::string>(),
                                        t[10].cast<std::uint64_t>(), t[11].cast<int>(),
                                        t[12].cast<double>(), t[13].cast<int>()});
                      }));
#endif
  m.def(
      "read_log", [](const std::filesystem::path& path) { return read_log(path.string()); },
      "path"_a,
        "A run folder's log.csv (or the file) as a dict of NumPy arrays by column.");
}
