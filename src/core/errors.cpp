// The errors of the library (errors.hpp): an InputError's message on one line.
#include "pedgait/errors.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "pedgait/robot.hpp"

namespace pedgait {

namespace {

// The message on one line whatever the input: control characters and bytes that are not UTF-8
// (from a file name or a value quoted from the file) written as \n, \xNN; a message longer
// than a line cut short.
std::string one_line(const std::string& text) {
  constexpr std::size_t kMaxLength = 400;
  std::string out;
  const auto hex = [&out](unsigned char c) {
    constexpr char digits[] = "0123456789abcdef";
    out += "\\x";
    out += digits[c >> 4];
    out += digits[c & 15];
  };
  std::size_t i = 0;
  while (i < text.size() && out.size() < kMaxLength) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n", ++i;
    } else if (c < 0x20 || c == 0x7F) {
      hex(c), ++i;
    } else if (c < 0x80) {
      out += static_cast<char>(c), ++i;
    } else {
      // a whole UTF-8 sequence as it is, a stray byte as \xNN
      const int n = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 1;
      const std::string seq = text.substr(i, static_cast<std::size_t>(n));
      if (n > 1 && seq.size() == static_cast<std::size_t>(n) && text_problem(seq).empty()) {
        out += seq, i += static_cast<std::size_t>(n);
      } else {
        hex(c), ++i;
      }
    }
  }
  if (i < text.size()) out += "...";
  return out;
}

// "FILE:LINE", or "FILE" where the line is not known (0)
std::string where(const std::string& file, int line) {
  std::string s = file;
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
  }
  return s;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string field, const std::string& what)
    : std::runtime_error(one_line(where(file, line) + ": " + field + ": " + what)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      reason_(one_line(what)) {}

SpecialFile special_file_kind(const std::string& path) noexcept {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) return SpecialFile::kFolder;
  if (fs::is_fifo(st) || fs::is_socket(st)) return SpecialFile::kPipeOrSocket;
  if (fs::is_character_file(st) || fs::is_block_file(st)) return SpecialFile::kDevice;
  return SpecialFile::kNone;
}

const char* special_file_name(SpecialFile kind) noexcept {
  switch (kind) {
    case SpecialFile::kFolder:
      return "a folder";
    case SpecialFile::kPipeOrSocket:
      return "a pipe or a socket";
    case SpecialFile::kDevice:
      return "a device";
    case SpecialFile::kNone:
      break;
  }
  return "";
}

std::string input_file_problem(const std::string& path) {
  // a named pipe blocks the opening until something writes to it: the run would wait forever;
  // a device is read up to the readers' limits (kMaxInputFileBytes)
  const SpecialFile kind = special_file_kind(path);
  if (kind == SpecialFile::kFolder || kind == SpecialFile::kPipeOrSocket) {
    return std::string("is ") + special_file_name(kind);
  }
  return {};
}

void refuse_folder(const std::string& path, const std::string& expected) {
  if (const std::string problem = input_file_problem(path); !problem.empty()) {
    throw InputError(path, 0, "file", problem + ", not " + expected);
  }
}

std::string read_input_file(const std::string& path, const std::string& expected) {
  refuse_folder(path, expected);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "file", "cannot be opened");
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputFileBytes) {
      throw InputError(path, 0, "file",
                       "longer than " + std::to_string(kMaxInputFileBytes >> 20) + " MB, not " +
                           expected);
    }
  }
  if (in.bad()) throw InputError(path, 0, "file", "cannot be read");
  return text;
}

}  // namespace pedgait
