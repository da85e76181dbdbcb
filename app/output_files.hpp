// Output files that are complete or absent: each is written under a temporary name in its own
// folder and renamed once written and closed, so that a full disk, a killed run or a failed
// write never leaves a truncated log.csv or summary.json behind (issue 11).
#pragma once

#include <filesystem>
#include <functional>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pedgait::cli {

// Writes `path` with `write`; throws std::runtime_error "PATH: cannot be written (reason)" when
// any write, the flush, the close or the rename fails. The temporary file is removed on every
// failure, and a file already at `path` is kept until the new one replaces it. A `path` that is
// a device, a FIFO or a socket (/dev/null, /dev/stdout) is written in place, never replaced.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

// A file written as a stream, complete or absent: it is written under its temporary name and
// renamed by commit(); destroyed before commit() (an error, an exception), it leaves nothing.
// For outputs that grow as a run goes (log.csv, view.html).
class AtomicFile {
 public:
  // Opens the temporary file; throws std::runtime_error "PATH: cannot be written (reason)".
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  void write(std::string_view text);
  // Throws as the constructor when a write has failed so far (a full disk shows early).
  void check();
  // Flushes, closes and renames the file to its path; throws as the constructor on failure (and
  // removes the temporary file).
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  // A file buffer that keeps the errno of its first failed write, flush or close: a writer of
  // stream() (the MCAP writer) sees only the stream's failbit, and errno changes after it.
  class ReasonBuf : public std::filebuf {
   public:
    int error = 0;
    ReasonBuf* close_keeping_reason();

   protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override;

   private:
    void keep(bool failed);
  };

  [[noreturn]] void fail(int error);
  std::filesystem::path path_, tmp_;
  ReasonBuf buf_;
  std::unique_ptr<std::ostream> out_;
  bool done_ = false;
  bool direct_ = false;  // path is a device, FIFO or socket: written in place, never renamed
};

// The input files of a command (what each is, its path), which none of its outputs may write over.
using InputFiles = std::vector<std::pair<std::string, std::string>>;

// Throws OptionError(flag, "'OUT' is WHOSE WHAT (PATH): ... would write over it") when the output
// `out` is one of `inputs` (the same file, a link or a hard link included). `whose` names the
// command's own ("the run's"), `writer` what writes ("the run").
void refuse_writing_over(const std::filesystem::path& out, const InputFiles& inputs,
                         const std::string& flag, const std::string& whose,
                         const std::string& writer);

// Where the note "wrote PATH" goes: stdout beside a file, stderr where `path` is a device or a
// pipe (`--out /dev/stdout`), so that the stream holds the output alone.
std::ostream& note_stream(const std::filesystem::path& path);

// The temporary name next to `path` that write_file_atomically uses (".NAME.tmp-PID").
std::filesystem::path temporary_path(const std::filesystem::path& path);

// Checks an output folder before any work: creates it (and its parents) and makes sure a file
// can be created in it. Throws std::runtime_error naming the flag ("--out: ...") when the path
// is a file, cannot be created or is not writable.
void prepare_output_dir(const std::filesystem::path& dir, const std::string& flag);

// Replaces the folder `dir` by `staged` (a complete folder written next to it): the old folder
// is removed only once the new one is complete. A file (or link) named `dir` is kept and the
// staged folder removed. Throws std::runtime_error naming `dir`.
void replace_dir(const std::filesystem::path& staged, const std::filesystem::path& dir);

}  // namespace pedgait::cli
