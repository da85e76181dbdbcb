// view.html: the built viewer with a run's data inlined; `pedgait view RUN_DIR` (re)writes it.
#include "viewer.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "output_files.hpp"
#include "pedgait/sim/run_log.hpp"
#include "registry.hpp"
#include "run_support.hpp"

namespace pedgait::cli {
namespace {

// the element of viewer/index.html that carries the run; the viewer reads null as "no run"
constexpr std::string_view kDataMarker =
    R"(<script type="application/json" id="pedgait-data">null</script>)";
constexpr std::string_view kDataOpen = R"(<script type="application/json" id="pedgait-data">)";

bool read_file(const std::filesystem::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return !in.bad();
}

}  // namespace

std::filesystem::path find_viewer_html() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* env = std::getenv("PEDGAIT_VIEWER_HTML"); env != nullptr && *env != '\0') {
    return fs::is_regular_file(env, ec) ? fs::path(env) : fs::path();
  }
  // the source tree's build first (fresh while developing), then the installed copy
  for (const char* candidate : {PEDGAIT_VIEWER_HTML, PEDGAIT_VIEWER_INSTALLED_HTML}) {
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return {};
}

std::string viewer_not_built_message() {
  return std::string("viewer not built: run `npm ci && npm run build` in ") + PEDGAIT_SOURCE_DIR +
         "/viewer (or set PEDGAIT_VIEWER_HTML to a built index.html), then `pedgait view RUN_DIR`";
}

std::string json_for_script(const nlohmann::json& value) {
  // invalid UTF-8 (a stray byte in a file) becomes U+FFFD rather than an exception
  const std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 64);
  for (const char ch : text) {
    // '<' occurs only inside JSON strings, where \u003c is the same character
    if (ch == '<') {
      out += "\\u003c";
    } else {
      out += ch;
    }
  }
  return out;
}

void append_json_string_body(std::string& out, std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  const auto escape = [&](unsigned code) {
    out += "\\u00";
    out += kHex[(code >> 4) & 0xf];
    out += kHex[code & 0xf];
  };
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        case '<': out += "\\u003c"; break;
        default:
          if (c < 0x20) {
            escape(c);
          } else {
            out += static_cast<char>(c);
          }
      }
      ++i;
      continue;
    }
    // a UTF-8 sequence: its length from the lead byte, each continuation byte 10xxxxxx, no
    // overlong form, no surrogate, at most U+10FFFF; else one U+FFFD for the lead byte
    std::size_t len = 0;
    unsigned code = 0;
    if (c >= 0xc2 && c <= 0xdf) {
      len = 2;
      code = c & 0x1fU;
    } else if (c >= 0xe0 && c <= 0xef) {
      len = 3;
      code = c & 0x0fU;
    } else if (c >= 0xf0 && c <= 0xf4) {
      len = 4;
      code = c & 0x07U;
    }
    bool valid = len > 0 && i + len <= n;
    for (std::size_t k = 1; valid && k < len; ++k) {
      valid = (p[i + k] & 0xc0U) == 0x80U;
      code = (code << 6) | (p[i + k] & 0x3fU);
    }
    if (valid) {
      valid = !(len == 3 && (code < 0x800 || (code >= 0xd800 && code <= 0xdfff))) &&
              !(len == 4 && (code < 0x10000 || code > 0x10ffff));
    }
    if (valid) {
      out.append(text.substr(i, len));
      i += len;
    } else {
      out += "\xef\xbf\xbd";  // U+FFFD
      ++i;
    }
  }
}

struct ViewWriter::Impl {
  std::string html;
  std::size_t at = 0;  // the data element's position in html
  std::unique_ptr<AtomicFile> file;
  std::string chunk;
};

ViewWriter::ViewWriter(const std::filesystem::path& run_dir) : impl_(std::make_unique<Impl>()) {
  const std::filesystem::path page = find_viewer_html();
  if (page.empty()) {
    message_ = viewer_not_built_message();
    return;
  }
  if (!read_file(page, impl_->html)) {
    message_ = "cannot read the viewer " + page.string();
    return;
  }
  impl_->at = impl_->html.find(kDataMarker);
  if (impl_->at == std::string::npos) {
    message_ = page.string() + ": not a pedgait viewer build (no data element); rebuild viewer/";
    return;
  }
  try {
    impl_->file = std::make_unique<AtomicFile>(run_dir / "view.html");
  } catch (const std::runtime_error& e) {
    message_ = e.what();
    return;
  }
  impl_->file->write(std::string_view(impl_->html).substr(0, impl_->at));
  impl_->file->write(kDataOpen);
  impl_->file->write(R"({"log_csv":")");
  ok_ = true;
}

ViewWriter::~ViewWriter() = default;

void ViewWriter::add_log_text(std::string_view text) {
  if (!ok_) return;
  std::string& chunk = impl_->chunk;
  chunk.clear();
  append_json_string_body(chunk, text);
  impl_->file->write(chunk);
}

bool ViewWriter::finish(const nlohmann::json& summary, std::string& message) {
  if (!ok_) {
    message = message_;
    return false;
  }
  try {
    AtomicFile& f = *impl_->file;
    f.write(R"(",)");
    if (decimals_ >= 0) f.write(R"("log_decimals":)" + std::to_string(decimals_) + ",");
    f.write(R"("summary":)");
    f.write(json_for_script(summary));
    f.write("}</script>");
    f.write(std::string_view(impl_->html).substr(impl_->at + kDataMarker.size()));
    f.commit();
    message = "wrote " + f.path().string();
  } catch (const std::runtime_error& e) {
    message = e.what();
    return false;
  }
  return true;
}

bool write_view_html(const std::filesystem::path& run_dir, std::string& message) {
  // a finished run's files, read back (`pedgait view`); a run writes view.html as it goes. The
  // log is checked first, as export-mcap and compare check it: a page of a broken log is none.
  check_run_log(run_dir);
  ViewWriter writer(run_dir);
  if (!writer.ok()) {
    message = writer.message();
    return false;
  }
  std::string problem;
  const std::optional<nlohmann::json> read = read_summary_json(run_dir, problem);
  if (!read) {
    message = problem + (problem.starts_with("cannot") ? "" : " (written by `pedgait run`?)");
    return false;
  }
  const nlohmann::json& summary = *read;
  std::string log_text;
  if (!read_file(run_dir / "log.csv", log_text)) {
    message = "cannot read " + (run_dir / "log.csv").string();
    return false;
  }
  // a long run's page carries its log rounded, as `pedgait run` writes it
  const auto lines = static_cast<std::size_t>(std::count(log_text.begin(), log_text.end(), '\n'));
  const int decimals = view_log_decimals(lines > 0 ? lines - 1 : 0);  // the header is no row
  if (decimals >= 0) {
    writer.set_log_decimals(decimals);
    std::string_view text(log_text);
    bool header = true;
    std::string line;
    while (!text.empty()) {
      const std::size_t end = text.find('\n');
      const std::string_view row = text.substr(0, end);
      line = header ? std::string(row) : round_csv_line(row, decimals);
      if (end != std::string_view::npos) line += '\n';
      writer.add_log_text(line);
      header = false;
      text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    }
  } else {
    writer.add_log_text(log_text);
  }
  return writer.finish(summary, message);
}

namespace {

// pedgait view RUN_DIR: (re)write view.html for a finished run, e.g. after building the viewer
const Registration view_command(51, [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "view", "Write RUN_DIR/view.html: the run in the browser viewer, one self-contained file");
  auto run_dir = std::make_shared<std::string>();
  sub->add_option("run_dir", *run_dir, "Folder of a run (log.csv, summary.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->callback([run_dir] {
    std::string message;
    bool ok = false;
    try {
      ok = write_view_html(*run_dir, message);
    } catch (const std::exception& e) {
      // a log.csv that is not a run's: as export-mcap says it, nothing written
      throw CLI::RuntimeError(report_error(e));
    }
    // a failure is reported as every command reports one: "pedgait: ..." and exit code 2
    if (!ok) throw CLI::RuntimeError(report_error(std::runtime_error(message)));
    std::cout << message << '\n';
  });
});

}  // namespace
}  // namespace pedgait::cli
