// The browser viewer (viewer/, issue 5): view.html for a finished run, and what `pedgait serve`
// needs to serve the same page live.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace pedgait::cli {

// Writes run_dir/view.html: the built viewer with run_dir/log.csv and run_dir/summary.json
// inlined, one self-contained file that opens from disk with no server and no network.
// Returns false with a one-line message when the viewer was not built or a file cannot be read
// or written; the run itself is not affected. On success the message names the file written.
// Throws (read_run_log: InputError naming the file, line and column) before writing anything
// when run_dir/log.csv is missing, empty, a header alone or cut short.
bool write_view_html(const std::filesystem::path& run_dir, std::string& message);

// view.html written as a run goes: the page up to its data element first, then log.csv's text as
// it is made (a JSON string, escaped for the <script> element), then summary.json and the rest of
// the page. The run's data element is {"log_csv": "...", "summary": {...}}. The file is complete
// or absent (AtomicFile).
class ViewWriter {
 public:
  // Reads the built viewer and opens run_dir/view.html's temporary file; ok() is false, with a
  // one-line message(), when the viewer was not built, cannot be read, or the file cannot be
  // created. Never throws for those.
  explicit ViewWriter(const std::filesystem::path& run_dir);
  ~ViewWriter();
  ViewWriter(const ViewWriter&) = delete;
  ViewWriter& operator=(const ViewWriter&) = delete;

  bool ok() const { return ok_; }
  const std::string& message() const { return message_; }
  // log.csv's text, in pieces (UTF-8; a byte that is not becomes U+FFFD)
  void add_log_text(std::string_view text);
  // The text given has its numbers rounded to so many places (a long run's compact copy); the
  // page says so ("log_decimals").
  void set_log_decimals(int decimals) { decimals_ = decimals; }
  // Writes the summary and the rest of the page and renames the file; false with a message
  // when a write fails (the file is then absent). On success the message names the file.
  bool finish(const nlohmann::json& summary, std::string& message);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool ok_ = false;
  int decimals_ = -1;
  std::string message_;
};

// Runs longer than this many cycles carry their log in view.html with numbers rounded to
// kViewDecimals places (the page then opens in a few seconds; log.csv keeps every digit).
inline constexpr long kViewExactRows = 20000;
inline constexpr int kViewDecimals = 5;
// The decimals of the page's copy of a log of `rows` rows: kViewDecimals for a long run, -1 (every
// digit) otherwise. The run and `pedgait view` both ask here.
inline int view_log_decimals(std::size_t rows) {
  return rows > static_cast<std::size_t>(kViewExactRows) ? kViewDecimals : -1;
}

// Appends `text` to `out` escaped as the inside of a JSON string that is safe in a <script>
// element ('"', '\\', control characters, '<' as \u003c; bytes that are not UTF-8 as U+FFFD).
void append_json_string_body(std::string& out, std::string_view text);

// The built viewer page (viewer/dist/index.html, or its installed copy); empty when not built.
// The environment variable PEDGAIT_VIEWER_HTML, when set, names the file to use.
std::filesystem::path find_viewer_html();
std::string viewer_not_built_message();

// JSON text that is safe inside an HTML <script> element: every '<' is written as \u003c, so
// that neither "</script" nor "<!--" can occur in it.
std::string json_for_script(const nlohmann::json& value);

}  // namespace pedgait::cli
