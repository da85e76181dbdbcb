// Reading the YAML input files (yaml_reader.hpp): one document, checked values, their lines.
#include "pedgait/yaml_reader.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "pedgait/number_text.hpp"
#include "pedgait/robot.hpp"

namespace pedgait {

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// the shortest text that reads back as x ("0.5", "1000", "1e-07")
std::string shortest(double x) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return ec == std::errc() ? std::string(buf.data(), end) : std::string("?");
}

// A whole scalar as a whole number of type T in decimal; the message of what is wrong otherwise.
template <typename T>
std::string parse_integer(std::string_view s, T& value, const char* kind) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range && end == s.data() + s.size()) {
    return "out of range '" + std::string(s) + "'";
  }
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    return std::string("not ") + kind + " '" + std::string(s) + "'";
  }
  return "";
}

// Sees the events of a YAML stream go by: where each document starts, and the first key given
// twice in one map of the first document, named by its path. Events, not nodes: an alias is one
// event however large the node it names, so the check takes time in proportion to the text.
class DocumentCheck : public YAML::EventHandler {
 public:
  struct Duplicate {
    int line = 0;
    std::string field;
  };
  explicit DocumentCheck(std::string_view text) : text_(text) {}
  std::vector<YAML::Mark> starts;
  std::optional<Duplicate> duplicate;
  // where the first quoted scalar with no closing quote on its line opens (a byte of the text):
  // the parser takes the rest of the file into one left open (a missing '"' swallowed the keys
  // after it, up to the next quote of the file)
  std::optional<std::size_t> unclosed;

  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    frames_.clear();
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { begin_node(nullptr, mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { begin_node(nullptr, mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    if (!unclosed) {
      if (const std::size_t at = open_quote(mark); at != std::string_view::npos) unclosed = at;
    }
    begin_node(&value, mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    std::string name = begin_node(nullptr, mark);
    open(false, std::move(name));
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    std::string name = begin_node(nullptr, mark);
    open(true, std::move(name));
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  // an open map or list: its own part of the path (".links", "[2]"), and where it stands
  struct Frame {
    bool is_map = false;
    std::string name;
    std::set<std::string> keys;  // of a map, so far
    bool at_key = true;          // of a map: the next node is a key (else its value)
    std::string value_name;      // of a map: the part of the path of the value to come
    std::size_t index = 0;       // of a list: the next entry
  };

  // A node starts inside the innermost open map or list: check it when it is a key, and return
  // its own part of the path.
  std::string begin_node(const std::string* scalar, const YAML::Mark& mark) {
    if (frames_.empty()) return "";
    Frame& f = frames_.back();
    if (!f.is_map) return "[" + std::to_string(f.index++) + "]";
    if (!f.at_key) {
      f.at_key = true;
      return f.value_name;
    }
    f.at_key = false;
    // a key that is not a plain name has no path; check_keys refuses it
    f.value_name = "." + (scalar ? *scalar : std::string("?"));
    if (scalar && !f.keys.insert(*scalar).second && !duplicate && starts.size() == 1) {
      duplicate = Duplicate{mark.line + 1, YamlReader::join(path(), *scalar)};
    }
    return "?";
  }

  void open(bool is_map, std::string name) {
    frames_.emplace_back();
    frames_.back().is_map = is_map;
    frames_.back().name = std::move(name);
  }

  // the path of the innermost open map or list: the parts of the open ones in a row
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) p += f.name;
    return p.empty() || p.front() != '.' ? p : p.substr(1);
  }

  // Whether a scalar starting at `mark` with a quote has its closing quote on the same line ('\"'
  // escapes a double quote, "''" is a single quote inside single quotes); one that starts
  // otherwise is not quoted. A quoted string over several lines is valid YAML, but no value of
  // the project's files is one, and a quote left open takes the keys after it up to the next
  // quote of the file (a comment's, say) into the string: refused as not closed.
  // The mark counts from after a byte-order mark, and stands on the node's anchor or tag when it
  // has one ("&a", "!!str"): the value starts after them, on that line or a later one.
  // The byte of the text where a quote opens that does not close on its line, else npos.
  std::size_t open_quote(const YAML::Mark& mark) const {
    constexpr std::size_t kNone = std::string_view::npos;
    if (mark.pos < 0) return kNone;
    std::size_t at = static_cast<std::size_t>(mark.pos) + (text_.starts_with("\xEF\xBB\xBF") ? 3 : 0);
    while (at < text_.size() && (text_[at] == '&' || text_[at] == '!')) {
      while (at < text_.size() && text_[at] != ' ' && text_[at] != '\t' && text_[at] != '\n' &&
             text_[at] != '\r') {
        ++at;
      }
      while (at < text_.size() &&
             (text_[at] == ' ' || text_[at] == '\t' || text_[at] == '\n' || text_[at] == '\r')) {
        ++at;
      }
    }
    if (at >= text_.size()) return kNone;
    const char q = text_[at];
    if (q != '"' && q != '\'') return kNone;
    for (std::size_t i = at + 1; i < text_.size(); ++i) {
      if (text_[i] == '\n' || text_[i] == '\r') return at;
      if (q == '"' && text_[i] == '\\') {
        ++i;
      } else if (text_[i] == q) {
        if (q == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
          ++i;
        } else {
          return kNone;
        }
      }
    }
    return at;
  }

  std::string_view text_;
  std::vector<Frame> frames_;
};

// The line and column (both from 1; the column in bytes) of the byte at `pos` of text.
std::pair<int, std::size_t> line_and_column(std::string_view text, std::size_t pos) noexcept {
  const std::string_view before = text.substr(0, pos);
  const std::size_t line_start = before.find_last_of('\n');
  const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  return {line, pos - (line_start == std::string_view::npos ? 0 : line_start + 1) + 1};
}

// The first byte of text that YAML does not allow as it is (C0 controls but tab, line feed and
// carriage return, and DEL); npos when there is none.
std::size_t first_control_character(std::string_view text) noexcept {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) return i;
  }
  return std::string_view::npos;
}

}  // namespace

std::string yaml_syntax_message(const std::string& m, int column) {
  const auto has = [&](const char* w) { return m.find(w) != std::string::npos; };
  const char* what = has("sequence flow")     ? "a list '[ ... ]' is not closed"
                     : has("map flow")        ? "a mapping '{ ... }' is not closed"
                     : has("end of sequence") ? "a list is not closed"
                     : has("end of map")      ? "a mapping is not closed"
                     : has("tab")             ? "a tab where indentation is expected (use spaces)"
                     : has("escape")          ? "an unknown escape in a quoted string"
                     : has("quote") || has("EOF")    ? "a quoted string or a block is not closed"
                     : has("block entry")            ? "a list entry '-' where none can stand"
                     : has("map value")              ? "a ':' where no value can stand"
                     : has("key")                    ? "a key where none can stand"
                     : has("anchor") || has("alias") ? "an anchor or alias that is not valid"
                     : has("tag")                    ? "a tag that is not valid"
                     : has("directive")              ? "a directive that is not valid"
                                                     : "the text does not parse";
  return "not valid YAML at column " + std::to_string(column + 1) + ": " + what;
}

YAML::Node load_one_document(const std::string& text, const std::string& file_name) {
  const auto syntax_error = [&](const YAML::Exception& e) {
    // the parser stops at a depth of lists and maps with the message "bad file"
    if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&e)) {
      return InputError(file_name, e.mark.line + 1, "yaml",
                        "not valid YAML: lists and maps nested more than " +
                            std::to_string(deep->depth()) + " deep");
    }
    // a raw control character (a NUL byte, say) on the line where the parser stopped, before its
    // stop, is the cause, whatever the parser's words ("unknown escape" for a NUL in a list); one
    // the parser took into a value or a comment is left to the value's reader. The parser's
    // positions do not count a UTF-8 byte-order mark; the column is the file's bytes, as the
    // unclosed quote's.
    const std::size_t bom = std::string_view(text).starts_with("\xEF\xBB\xBF") ? 3 : 0;
    if (const std::size_t c = first_control_character(std::string_view(text).substr(bom));
        c != std::string::npos && e.mark.pos >= 0 && c <= static_cast<std::size_t>(e.mark.pos)) {
      const auto [line, column] = line_and_column(text, bom + c);
      if (line == e.mark.line + 1) {
        char code[8];
        std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned char>(text[bom + c]));
        return InputError(file_name, line, "yaml",
                          "not valid YAML at column " + std::to_string(column) +
                              ": a control character (" + code +
                              "); YAML text allows tab, line feed and carriage return only");
      }
    }
    return InputError(file_name, e.mark.line + 1, "yaml",
                      yaml_syntax_message(e.msg, e.mark.column));
  };
  // the events of the first two documents. YAML::LoadAll is not used: on some malformed text (a
  // leading ',') the parser hands out one empty document after another without reading on, and
  // LoadAll never returns
  // the positions of the checks are the text's bytes: a file in UTF-16 or UTF-32 (the parser would
  // decode it) is refused by its byte-order mark
  for (const std::string_view bom : {std::string_view("\xFF\xFE", 2), std::string_view("\xFE\xFF", 2),
                                     std::string_view("\x00\x00\xFE\xFF", 4)}) {
    if (std::string_view(text).starts_with(bom)) {
      throw InputError(file_name, 1, "yaml", "the file is UTF-16 or UTF-32: save it as UTF-8");
    }
  }
  // a line ended by a carriage return alone (an old Mac text file): the parser reads the whole
  // file as one line and finds a ':' where none can stand
  for (std::size_t cr = text.find('\r'); cr != std::string::npos; cr = text.find('\r', cr + 1)) {
    if (cr + 1 < text.size() && text[cr + 1] == '\n') continue;
    throw InputError(file_name, line_and_column(text, cr).first, "yaml",
                     "a line ends in a carriage return alone (an old Mac text file): save the "
                     "file with line feeds (LF or CRLF)");
  }
  std::istringstream in(text);
  DocumentCheck check(text);
  try {
    YAML::Parser parser(in);
    while (check.starts.size() < 2 && parser.HandleNextDocument(check)) {
      const auto& s = check.starts;
      if (s.size() == 2 && s[1].pos <= s[0].pos) {
        throw InputError(file_name, s[0].line + 1, "yaml",
                         "not valid YAML (the parser stops here)");
      }
    }
  } catch (const YAML::Exception& e) {
    throw syntax_error(e);
  }
  if (check.unclosed) {
    const auto [line, column] = line_and_column(text, *check.unclosed);
    throw InputError(file_name, line, "yaml",
                     "a quoted string opened at column " + std::to_string(column) +
                         " does not close on its line (a closing quote missing? pedgait's "
                         "files take no quoted string over several lines)");
  }
  if (check.starts.size() >= 2) {
    throw InputError(file_name, check.starts[1].line + 1, "yaml",
                     "a second YAML document (a file holds one; '---' starts another)");
  }
  if (check.duplicate) {
    throw InputError(file_name, check.duplicate->line, check.duplicate->field, "duplicate key");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw syntax_error(e);
  }
}

YamlReader::YamlReader(std::string file, std::string document)
    : file_(std::move(file)), document_(std::move(document)) {}

void YamlReader::fail(const YAML::Node& node, const std::string& field,
                      const std::string& message) const {
  // an empty value is null, and yaml-cpp marks it where the parser went on (often the next
  // line): the line of its key, when known, names it better. A node without a mark is the empty
  // document: the file's first line.
  const auto key = lines_.find(field);
  int line = 0;
  if (node.IsDefined() && (!node.IsNull() || key == lines_.end())) {
    line = std::max(node.Mark().line + 1, 1);
  } else if (key != lines_.end()) {
    line = key->second;
  }
  throw InputError(file_, line, field, message);
}

void YamlReader::require_present(const YAML::Node& node, const std::string& field) const {
  if (!node.IsDefined()) fail(node, field, "missing");
}

void YamlReader::remember(const YAML::Node& node, const std::string& field) {
  if (node.IsDefined() && !node.Mark().is_null()) lines_[field] = node.Mark().line + 1;
}

int YamlReader::line(const std::string& field) const {
  const auto it = lines_.find(field);
  return it == lines_.end() ? 0 : it->second;
}

std::string YamlReader::join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string YamlReader::entry(const std::string& list, std::size_t index) {
  return list + "[" + std::to_string(index) + "]";
}

void YamlReader::check_keys(const YAML::Node& map, const std::string& field,
                            const std::vector<std::string>& known) {
  const std::string name = field.empty() ? document_ : field;
  require_present(map, name);
  if (!map.IsMap()) fail(map, name, "expected a map");
  remember(map, field);
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) {
      fail(kv.first, name, "a key must be a plain name, not a list, a map or empty");
    }
    const std::string& key = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(kv.first, join(field, key), "unknown key (expected one of: " + list + ")");
    }
    // the key's line until its value is read
    remember(kv.first, join(field, key));
  }
}

double YamlReader::number(const YAML::Node& node, const std::string& field,
                          const NumberBounds& bounds) {
  require_present(node, field);
  if (!node.IsScalar()) fail(node, field, "expected a number");
  remember(node, field);
  // YAML spells the non-finite values .inf and .nan; name them as such
  const std::string_view s = trim(node.Scalar());
  std::string lower(s);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan") {
    fail(node, field, "not finite '" + std::string(s) + "'");
  }
  const ParsedNumber parsed = parse_number(s);
  if (!parsed.error.empty()) fail(node, field, parsed.error);
  const double x = parsed.value;
  // the bounds, each side as the message says it
  if (bounds.greater_than && !(x > *bounds.greater_than)) {
    fail(node, field, "must be > " + shortest(*bounds.greater_than));
  }
  if (bounds.at_least && !(x >= *bounds.at_least)) {
    fail(node, field, "must be >= " + shortest(*bounds.at_least));
  }
  if (bounds.less_than && !(x < *bounds.less_than)) {
    fail(node, field, "must be < " + shortest(*bounds.less_than));
  }
  if (bounds.at_most && !(x <= *bounds.at_most)) {
    fail(node, field, "must be <= " + shortest(*bounds.at_most));
  }
  return x;
}

std::int64_t YamlReader::integer(const YAML::Node& node, const std::string& field) {
  require_present(node, field);
  if (!node.IsScalar()) fail(node, field, "expected an integer");
  remember(node, field);
  std::int64_t value = 0;
  const std::string error = parse_integer(trim(node.Scalar()), value, "an integer");
  if (!error.empty()) fail(node, field, error);
  return value;
}

std::uint64_t YamlReader::unsigned_integer(const YAML::Node& node, const std::string& field) {
  require_present(node, field);
  require_present(node, field);
  if (!node.IsScalar()) fail(node, field, "expected a non-negative integer");
  remember(node, field);
  std::uint64_t value = 0;
  const std::string error = parse_integer(trim(node.Scalar()), value, "a non-negative integer");
  if (!error.empty()) fail(node, field, error);
  return value;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& field) {
  require_present(node, field);
  if (!node.IsScalar()) fail(node, field, "expected true or false");
  remember(node, field);
  const std::string& s = node.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  fail(node, field, "expected true or false, not '" + s + "'");
}

std::string YamlReader::string(const YAML::Node& node, const std::string& field) {
  require_present(node, field);
  if (!node.IsScalar()) fail(node, field, "expected a string");
  remember(node, field);
  if (node.Scalar().empty()) fail(node, field, "empty string");
  if (const std::string problem = text_problem(node.Scalar()); !problem.empty()) {
    fail(node, field, problem);
  }
  return node.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& field,
                                        std::size_t count) {
  require_present(node, field);
  const std::string expected = "expected a list of " + std::to_string(count) + " numbers";
  if (!node.IsSequence()) fail(node, field, expected);
  remember(node, field);
  if (node.size() != count) fail(node, field, expected + ", found " + std::to_string(node.size()));
  std::vector<double> values;
  values.reserve(count);
  for (std::size_t i = 0; i < count; ++i) values.push_back(number(node[i], entry(field, i)));
  return values;
}

std::vector<std::string> YamlReader::strings(const YAML::Node& node, const std::string& field) {
  require_present(node, field);
  if (!node.IsSequence()) fail(node, field, "expected a list of strings");
  remember(node, field);
  std::vector<std::string> values;
  values.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) values.push_back(string(node[i], entry(field, i)));
  return values;
}

std::vector<std::vector<std::string>> YamlReader::string_lists(const YAML::Node& node,
                                                               const std::string& field) {
  require_present(node, field);
  if (!node.IsSequence()) fail(node, field, "expected a list of lists, like [[a, b], [c]]");
  remember(node, field);
  std::vector<std::vector<std::string>> values;
  values.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) values.push_back(strings(node[i], entry(field, i)));
  return values;
}

}  // namespace pedgait
