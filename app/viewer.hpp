// The browser viewer (viewer/, issue 5): view.html for a finished run, and what `pedgait serve`
// needs to serve the same page live.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace pedgait::cli {

// Writes run_dir/view.html: the built viewer with run_dir/log.csv and run_dir/summary.json
// inlined, one self-contained file that opens from disk with no server and no network.
// Returns false with a one-line message when the viewer was not built or a file cannot be read
// or written; the run itself is not affected. On success the message names the file written.
bool write_view_html(const std::filesystem::path& run_dir, std::string& message);

// The built viewer page (viewer/dist/index.html, or its installed copy); empty when not built.
// The environment variable PEDGAIT_VIEWER_HTML, when set, names the file to use.
std::filesystem::path find_viewer_html();
std::string viewer_not_built_message();

// JSON text that is safe inside an HTML <script> element: every '<' is written as \u003c, so
// that neither "</script" nor "<!--" can occur in it.
std::string json_for_script(const nlohmann::json& value);

}  // namespace pedgait::cli
