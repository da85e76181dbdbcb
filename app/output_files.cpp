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

void AtomicFile::ReasonBuf::keep(bool failed) {
  if (failed && error == 0) error = errno;
}
AtomicFile::ReasonBuf::int_type AtomicFile::ReasonBuf::overflow(int_type c) {
  errno = 0;
  // eof is the failure whatever c is (a flush, overflow(eof), that succeeds returns not_eof)
  const int_type r = std::filebuf::overflow(c);
  keep(traits_type::eq_int_type(r, traits_type::eof()));
  return r;
}
std::streamsize AtomicFile::ReasonBuf::xsputn(const char* s, std::streamsize n) {
  errno = 0;
  const std::streamsize r = std::filebuf::xsputn(s, n);
  keep(r < n);
  return r;
}
int AtomicFile::ReasonBuf::sync() {
  errno = 0;
  const int r = std::filebuf::sync();
  keep(r != 0);
  return r;
}
AtomicFile::ReasonBuf* AtomicFile::ReasonBuf::close_keeping_reason() {
  if (!is_open()) return this;
  errno = 0;
  const bool closed = close() != nullptr;
  keep(!closed);
  return closed ? this : nullptr;
}

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)), tmp_(temporary_path(path_)) {
  // a device, a FIFO or a socket (`--out /dev/null`, `/dev/stdout`) is written as it is: the
  // rename would put a regular file in its place (in /dev, as root), and it holds no half file
  const SpecialFile kind = special_file_kind(path_.string());
  direct_ = kind == SpecialFile::kPipeOrSocket || kind == SpecialFile::kDevice;
  if (direct_) tmp_ = path_;
  out_ = std::make_unique<std::ostream>(&buf_);
  errno = 0;
  if (!buf_.open(tmp_, std::ios::out | std::ios::binary | std::ios::trunc)) {
    out_->setstate(std::ios::failbit);
    fail(errno);
  }
}

AtomicFile::~AtomicFile() {
  if (done_) return;
  buf_.close();
  std::error_code ignored;
  if (!direct_) fs::remove(tmp_, ignored);
}

std::ostream& AtomicFile::stream() {
  return *out_;
}

void AtomicFile::write(std::string_view text) {
  out_->write(text.data(), static_cast<std::streamsize>(text.size()));
}

void AtomicFile::check() {
  if (out_->fail()) fail(buf_.error);
}

void AtomicFile::fail(int error) {
  done_ = true;
  buf_.close();
  std::error_code ignored;
  if (!direct_) fs::remove(tmp_, ignored);
  throw std::runtime_error(path_.string() + ": cannot be written" + reason(error));
}

void AtomicFile::commit() {
  // the data reaches the file at flush and close; a full disk shows there
  out_->flush();
  if (!buf_.close_keeping_reason()) out_->setstate(std::ios::failbit);
  if (out_->fail()) fail(buf_.error);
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

void refuse_writing_over(const fs::path& out, const InputFiles& inputs, const std::string& flag,
                         const std::string& whose, const std::string& writer) {
  for (const auto& [what, in] : inputs) {
    std::error_code ec;
    if (!in.empty() && fs::equivalent(in, out, ec)) {
      throw OptionError(flag, "'" + out.string() + "' is " + whose + " " + what + " (" + in +
                                  "): " + writer + " would write over it");
    }
  }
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
