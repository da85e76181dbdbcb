#include "output_files.hpp"
#include "registry.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include "pedgait/errors.hpp"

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

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)), tmp_(temporary_path(path_)) {
  // a device, a FIFO or a socket (`--out /dev/null`, `/dev/stdout`) is written as it is: the
  // rename would put a regular file in its place (in /dev, as root), and it holds no half file
  const SpecialFile kind = special_file_kind(path_.string());
  direct_ = kind == SpecialFile::kPipeOrSocket || kind == SpecialFile::kDevice;
  if (direct_) tmp_ = path_;
  errno = 0;
  out_ = std::make_unique<std::ofstream>(tmp_, std::ios::binary | std::ios::trunc);
  if (!*out_) fail(errno);
}

AtomicFile::~AtomicFile() {
  if (done_) return;
  out_->close();
  std::error_code ignored;
  if (!direct_) fs::remove(tmp_, ignored);
}

std::ostream& AtomicFile::stream() {
  return *out_;
}

void AtomicFile::write(std::string_view text) {
  errno = 0;
  out_->write(text.data(), static_cast<std::streamsize>(text.size()));
  // the reason of the first failed write (errno changes after it)
  if (out_->fail() && error_ == 0) error_ = errno;
}

void AtomicFile::check() {
  if (out_->fail()) fail(error_);
}

void AtomicFile::fail(int error) {
  done_ = true;
  out_->close();
  std::error_code ignored;
  if (!direct_) fs::remove(tmp_, ignored);
  throw std::runtime_error(path_.string() + ": cannot be written" + reason(error));
}

void AtomicFile::commit() {
  // the data reaches the file at flush and close; a full disk shows there
  errno = 0;
  out_->flush();
  out_->close();
  if (out_->fail()) fail(errno);
  if (direct_) {
    done_ = true;
    return;
  }
  std::error_code ec;
  fs::rename(tmp_, path_, ec);
  if (ec) fail(ec.value());
  done_ = true;
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path);
  write(file.stream());
  file.commit();
}

std::ostream& note_stream(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) ? std::cout : std::cerr;
}

void prepare_output_dir(const fs::path& dir, const std::string& flag) {
  const std::string name = "'" + dir.string() + "'";
  if (dir.empty()) throw OptionError(flag, "an output folder is required");
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw OptionError(flag, name + " is not a folder");
  }
  if (!fs::exists(status)) {
    fs::create_directories(dir, ec);
    if (ec) throw OptionError(flag, name + " cannot be created" + reason(ec.value()));
  }
  // a file must be creatable in it (permissions, a read-only file system)
  const fs::path probe = temporary_path(dir / "write-check");
  errno = 0;
  {
    std::ofstream f(probe, std::ios::binary | std::ios::trunc);
    if (!f) throw OptionError(flag, name + " is not writable" + reason(errno));
  }
  fs::remove(probe, ec);
}

void replace_dir(const fs::path& staged, const fs::path& dir) {
  std::error_code ec;
  // a folder written before is replaced; anything else of that name is not the tool's to remove
  const fs::file_status status = fs::symlink_status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) {
    fs::remove_all(staged, ec);
    throw std::runtime_error(dir.string() + ": cannot be written (a file of that name is in the "
                             "way; the folder is not put in its place)");
  }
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
