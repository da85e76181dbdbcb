// Reading the YAML input files (robot, gait, scenario): one document per file, each value checked
// as it is read and remembered with its line, every error an InputError naming file, line, field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pedgait/errors.hpp"

namespace pedgait {

// The one YAML document of a file. Throws InputError for text that does not parse (field "yaml",
// the message of yaml_syntax_message), for a second document (field "yaml", the line of the
// '---' that starts it: a file holds one, a second one is refused rather than ignored) and for a
// key given twice in one map (YAML would keep the first value and drop the second without a
// word; the field is the key's path, "links.thigh", "commands[0].v").
YAML::Node load_one_document(const std::string& text, const std::string& file_name);

// What is wrong with YAML text, in the project's words, from the parser's message and the
// 0-based column where it stopped: "not valid YAML at column 12: a list '[ ... ]' is not closed".
std::string yaml_syntax_message(const std::string& parser_message, int column);

// Bounds a number must keep; each side is optional: {.greater_than = 0, .at_most = 1000}.
struct NumberBounds {
  std::optional<double> greater_than = {};  // "must be > x"
  std::optional<double> at_least = {};      // "must be >= x"
  std::optional<double> less_than = {};     // "must be < x"
  std::optional<double> at_most = {};       // "must be <= x"
};

// Reads the values of one file. Fields are named by their path: map keys joined with '.', list
// entries as [i] ("legs.FL.base", "groups[1][0]"); the line of every field read is remembered,
// so that an error found later (validating the whole robot) can name it.
// Every accessor refuses a node that is not there ("missing", on line 0: check for a required
// key yourself to name the line of its map).
class YamlReader {
 public:
  // `file` names the file in every error; `document` names the whole document as a field, for
  // errors in its top-level map ("robot", "scenario", "gait").
  explicit YamlReader(std::string file, std::string document = "document");

  const std::string& file() const { return file_; }

  // Throws InputError(file, the node's line, field, message). An empty value (null) is named on
  // the line of its key when check_keys has seen it; a node that is not there on line 0.
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const;

  // A map whose keys are all plain names among `known`: "expected a map", "a key must be a plain
  // name, not a list, a map or empty", "unknown key (expected one of: a, b)". `field` is the
  // map's path ("" for the top level). Keys given twice are refused by load_one_document. The
  // line of each key is remembered (until its value is read).
  void check_keys(const YAML::Node& map, const std::string& field,
                  const std::vector<std::string>& known);

  // A finite number within `bounds`: "expected a number", "not a number 'abc'", "out of range
  // '1e999'", "not finite '.inf'", "must be > 0".
  double number(const YAML::Node& node, const std::string& field, const NumberBounds& bounds = {});
  // Whole numbers in decimal: "not an integer '1.5'", "not a non-negative integer '-1'".
  std::int64_t integer(const YAML::Node& node, const std::string& field);
  std::uint64_t unsigned_integer(const YAML::Node& node, const std::string& field);
  // true or false (also True, TRUE, False, FALSE); nothing else ("yes", "on" and 1 are refused).
  bool boolean(const YAML::Node& node, const std::string& field);
  // A non-empty string of valid UTF-8 without control characters (a name that ends up in logs,
  // JSON and one-line messages): "expected a string", "empty string", "is not valid UTF-8".
  std::string string(const YAML::Node& node, const std::string& field);

  // A list of exactly `count` numbers, [0.75, 0.20]; an entry's error names the entry
  // ("center_of_mass[1]").
  std::vector<double> numbers(const YAML::Node& node, const std::string& field, std::size_t count);
  // A list of strings, [L1, R2] (possibly empty); each as string().
  std::vector<std::string> strings(const YAML::Node& node, const std::string& field);
  // A list of lists of strings, [[L1, R2], [R1, L2]] (the groups of a gait).
  std::vector<std::vector<std::string>> string_lists(const YAML::Node& node,
                                                     const std::string& field);

  // The line a field was read from (the node of a value, the first key of a map); 0 when no
  // field of that path was read.
  int line(const std::string& field) const;
  // Every field read so far with its line.
  const std::map<std::string, int>& lines() const { return lines_; }

  // "parent.key" ("key" at the top level) and "list[i]".
  static std::string join(const std::string& parent, const std::string& key);
  static std::string entry(const std::string& list, std::size_t index);

 private:
  void remember(const YAML::Node& node, const std::string& field);
  // "missing" (line 0) for a node that is not there
  void require_present(const YAML::Node& node, const std::string& field) const;

  std::string file_;
  std::string document_;
  std::map<std::string, int> lines_;
};

}  // namespace pedgait
