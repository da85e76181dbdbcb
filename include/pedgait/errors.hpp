// The errors of the library: a wrong configuration value, and bad input in a file.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace pedgait {

// Error in a robot or planner configuration; `field` names the offending value ("legs.FL.base").
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string field, const std::string& message)
      : std::runtime_error(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// Bad input in a file: the message reads "FILE:LINE: FIELD: what is wrong" ("FILE: FIELD: what is
// wrong" where no line is known: line 0), on one line whatever the input (control characters and bytes that are not UTF-8 written as \n, \xNN; a message
// longer than a line cut short).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when unknown
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }  // the message without file and field

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string reason_;
};

// What a path is when it is neither a regular file nor absent: the tests of the readers and
// writers that must not treat it as a file (a folder cannot be read or replaced, a named pipe
// blocks its opening until the other end is opened, a device may never end).
enum class SpecialFile { kNone, kFolder, kPipeOrSocket, kDevice };
// kNone for a regular file, a path that does not exist or cannot be looked at (its opening then
// says why); symbolic links are followed.
SpecialFile special_file_kind(const std::string& path) noexcept;
// "a folder", "a pipe or a socket", "a device" ("" for kNone).
const char* special_file_name(SpecialFile kind) noexcept;

// Why path cannot be read as an input file: "is a folder" or "is a pipe or a socket"; empty when
// it can be opened as one (or does not exist: the opening then says so).
std::string input_file_problem(const std::string& path);

// Throws InputError(path, 0, "file", ...) when path is a folder (a stream opens one and then
// fails at its first read, "read error" on line 0), a named pipe (its opening would wait for a
// writer forever) or a socket. `expected` names what the file should be ("a scenario file").
void refuse_folder(const std::string& path, const std::string& expected);

// The whole text of an input file (a robot, gait or scenario YAML file): refuse_folder, then
// InputError(path, 0, "file", ...) when it cannot be opened or holds more than kMaxInputFileBytes
// (a device or stream that never ends, /dev/zero, is refused there instead of filling memory).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;
std::string read_input_file(const std::string& path, const std::string& expected);

}  // namespace pedgait
