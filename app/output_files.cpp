#include "output_files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace pedgait::cli {

namespace fs = std::filesystem;

namespace {

std::string reason(int error) {
  return error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string();
}

}  // namespace

fs::path temporary_path(const fs::path& path) {
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  return path.parent_path() / name;
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = temporary_path(path);
  std::error_code ignored;
  const auto fail = [&](int error) {
    fs::remove(tmp, ignored);
    throw std::runtime_error(path.string() + ": cannot be written" + reason(error));
  };
  errno = 0;
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) fail(errno);
  try {
    write(out);
  } catch (...) {
    out.close();
    fs::remove(tmp, ignored);
    throw;
  }
  // the data reaches the file at flush and close; a full disk shows there
  errno = 0;
  out.flush();
  out.close();
  if (out.fail()) fail(errno);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) fail(ec.value());
}

void prepare_output_dir(const fs::path& dir, const std::string& flag) {
  const std::string name = flag + ": '" + dir.string() + "'";
  if (dir.empty()) throw std::runtime_error(flag + ": an output folder is required");
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw std::runtime_error(name + " is not a folder");
  }
  if (!fs::exists(status)) {
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error(name + " cannot be created" + reason(ec.value()));
  }
  // a file must be creatable in it (permissions, a read-only file system)
  const fs::path probe = temporary_path(dir / "write-check");
  errno = 0;
  {
    std::ofstream f(probe, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(name + " is not writable" + reason(errno));
  }
  fs::remove(probe, ec);
}

void replace_dir(const fs::path& staged, const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (ec) {
    fs::remove_all(staged, ec);
    throw std::runtime_error(dir.string() + ": cannot be replaced" + reason(ec.value()));
  }
  fs::rename(staged, dir, ec);
  if (ec) {
    const int error = ec.value();
    fs::remove_all(staged, ec);
    throw std::runtime_error(dir.string() + ": cannot be written" + reason(error));
  }
}

}  // namespace pedgait::cli
