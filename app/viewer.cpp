// view.html: the built viewer with a run's data inlined; `pedgait view RUN_DIR` (re)writes it.
#include "viewer.hpp"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "output_files.hpp"
#include "registry.hpp"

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

bool write_view_html(const std::filesystem::path& run_dir, std::string& message) {
  const std::filesystem::path page = find_viewer_html();
  if (page.empty()) {
    message = viewer_not_built_message();
    return false;
  }
  std::string html, summary_text, log_text;
  if (!read_file(page, html)) {
    message = "cannot read the viewer " + page.string();
    return false;
  }
  const std::size_t at = html.find(kDataMarker);
  if (at == std::string::npos) {
    message = page.string() + ": not a pedgait viewer build (no data element); rebuild viewer/";
    return false;
  }
  for (const auto& [name, text] :
       {std::pair{"summary.json", &summary_text}, std::pair{"log.csv", &log_text}}) {
    if (!read_file(run_dir / name, *text)) {
      message = "cannot read " + (run_dir / name).string();
      return false;
    }
  }
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(summary_text);
  } catch (const nlohmann::json::parse_error& e) {
    message = (run_dir / "summary.json").string() + ": not valid JSON at byte " +
              std::to_string(e.byte) + " (written by `pedgait run`?)";
    return false;
  }

  // build the page: everything before the marker, the data element, everything after it
  const nlohmann::json run = {{"summary", std::move(summary)}, {"log_csv", std::move(log_text)}};
  const std::filesystem::path out_path = run_dir / "view.html";
  try {
    write_file_atomically(out_path, [&](std::ostream& out) {
      out.write(html.data(), static_cast<std::streamsize>(at));
      out << kDataOpen << json_for_script(run) << "</script>";
      out << std::string_view(html).substr(at + kDataMarker.size());
    });
  } catch (const std::runtime_error& e) {
    message = e.what();
    return false;
  }
  message = "wrote " + out_path.string();
  return true;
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
    const bool ok = write_view_html(*run_dir, message);
    (ok ? std::cout : std::cerr) << message << '\n';
    if (!ok) throw CLI::RuntimeError(1);
  });
});

}  // namespace
}  // namespace pedgait::cli
