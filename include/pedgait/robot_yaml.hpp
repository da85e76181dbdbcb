// Loading a robot from YAML (robots/chariot3.yaml is the reference file).
#pragma once

#include <string>

#include "pedgait/errors.hpp"
#include "pedgait/robot.hpp"

namespace pedgait {

// Reads and validates a robot file: one YAML document (yaml_reader.hpp). Unknown keys are errors
// (a typo must not pass silently); every error is an InputError naming the file, line and field.
Robot load_robot_yaml(const std::string& path);
// Same, from YAML text; `name` is used in error messages.
Robot parse_robot_yaml(const std::string& text, const std::string& name);

}  // namespace pedgait
