#include "pedgait/robot_yaml.hpp"
namespace pedgait {
InputError::InputError(std::string file, int line, std::string field, const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + field + ": " + what),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}
}  // namespace pedgait
