// Loading a robot from YAML (robots/chariot3.yaml is the reference file).
#pragma once

#include <stdexcept>
#include <string>

#include "pedgait/robot.hpp"

namespace pedgait {

// Bad input in a file: the message reads "FILE:LINE: FIELD: what is wrong".
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when unknown
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

// The readers take a file's one YAML document; a second one is an error, not ignored. Returns the
// 1-based line where a second document starts ('---'), 0 when there is none. Throws InputError
// (field "yaml") when the text is not valid YAML.
int second_yaml_document_line(const std::string& text, const std::string& name);

// What is wrong with YAML text, in the project's words, from the parser's message and the
// 0-based column where it stopped: "not valid YAML at column 12: a list '[ ... ]' is not closed".
std::string yaml_syntax_message(const std::string& parser_message, int column);

// Reads and validates a robot file. Unknown keys are errors (a typo must not pass silently).
Robot load_robot_yaml(const std::string& path);
// Same, from YAML text; `name` is used in error messages.
Robot parse_robot_yaml(const std::string& text, const std::string& name);

}  // namespace pedgait
