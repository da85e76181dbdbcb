// pedgait urdf [--robot FILE] [--out FILE]: the robot's physics model as URDF (docs/tools.md).
#include <iostream>
#include <memory>

#include "output_files.hpp"
#include "flag_checks.hpp"
#include "registry.hpp"
#include "run_support.hpp"

#ifdef PEDGAIT_HAVE_SIM_ODE
#include "pedgait/sim_ode/urdf.hpp"
#endif

namespace pedgait::cli {
namespace {

struct UrdfRequest {
  std::string robot;
  std::string out;  // empty: stdout
};

void add_urdf(CLI::App& app) {
  auto rq = std::make_shared<UrdfRequest>();
  auto* sub = app.add_subcommand("urdf", "the robot's physics model as URDF");
  sub->add_option("--robot", rq->robot, "YAML robot file (default: built-in Chariot III)")
      ->check(non_empty());
  sub->add_option("--out", rq->out, "the URDF file (default: standard output)");
  sub->callback([rq] {
    try {
#ifdef PEDGAIT_HAVE_SIM_ODE
      const Robot robot = load_robot_or_default(rq->robot);
      const std::string text = ode::robot_urdf(robot);
      if (rq->out.empty()) {
        std::cout << text;
      } else {
        refuse_writing_over(rq->out, {{"robot file", rq->robot}}, "--out", "the", "the URDF");
        write_file_atomically(rq->out, [&](std::ostream& f) { f << text; });
        note_stream(rq->out) << "wrote " << rq->out << '\n';
      }
#else
      throw std::runtime_error(
          "urdf: this build has no physics model (apt-get install libode-dev, then rebuild)");
#endif
    } catch (const std::exception& e) {
      throw CLI::RuntimeError(report_error(e));
    }
  });
}

const Registration urdf_cmd(60, add_urdf);

}  // namespace
}  // namespace pedgait::cli
