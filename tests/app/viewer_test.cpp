// Tests of app/viewer.cpp's JSON string writer: log text inside view.html's <script> element.
// Expected texts by hand from RFC 8259 (the escapes) and RFC 3629 (which byte sequences are
// UTF-8); every output is also parsed back by nlohmann::json, a reader that is not ours.
#include "viewer.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "command_line.hpp"
#include "json_depth.hpp"
#include "pedgait/errors.hpp"
#include "registry.hpp"
#include "run_support.hpp"
#include "temp_file.hpp"

namespace pedgait::cli {
namespace {

std::string body(std::string_view text) {
  std::string out;
  append_json_string_body(out, text);
  return out;
}

// what a JSON reader makes of the string
std::string parsed(std::string_view text) {
  return nlohmann::json::parse("\"" + body(text) + "\"").get<std::string>();
}

TEST(JsonStringBody, EscapesQuotesBackslashesControlsAndTheOpeningOfATag) {
  EXPECT_EQ(body("t,v\n0.03,0.5\n"), "t,v\\n0.03,0.5\\n");
  EXPECT_EQ(body("a\"b\\c"), "a\\\"b\\\\c");
  EXPECT_EQ(body("\r\t"), "\\r\\t");
  EXPECT_EQ(body(std::string("\x01\x1f", 2)), "\\u0001\\u001f");
  EXPECT_EQ(body(std::string(1, '\0')), "\\u0000");
  // "</script" and "<!--" cannot occur: every '<' is \u003c
  EXPECT_EQ(body("</script><!--"), "\\u003c/script>\\u003c!--");
  EXPECT_EQ(parsed("</script>"), "</script>");
}

TEST(JsonStringBody, KeepsUtf8AndReplacesWhatIsNot) {
  // two-, three- and four-byte characters pass as they are
  EXPECT_EQ(body("\xc3\xa9\xe2\x82\xac\xf0\x9f\xa6\xbf"), "\xc3\xa9\xe2\x82\xac\xf0\x9f\xa6\xbf");
  const std::string fffd = "\xef\xbf\xbd";
  EXPECT_EQ(body("\xff"), fffd);                                 // never a UTF-8 byte
  EXPECT_EQ(body("a\x80z"), "a" + fffd + "z");                    // a lone continuation byte
  EXPECT_EQ(body("\xc3"), fffd);                                 // cut short at the end
  EXPECT_EQ(body("\xc3z"), fffd + "z");                           // cut short by an ASCII byte
  EXPECT_EQ(body("\xc0\xaf"), fffd + fffd);                       // overlong '/'
  EXPECT_EQ(body("\xe0\x80\xaf"), fffd + fffd + fffd);            // overlong, three bytes
  EXPECT_EQ(body("\xed\xa0\x80"), fffd + fffd + fffd);            // a surrogate, U+D800
  EXPECT_EQ(body("\xf4\x90\x80\x80"), fffd + fffd + fffd + fffd);  // above U+10FFFF
  EXPECT_EQ(body("\xf4\x8f\xbf\xbf"), "\xf4\x8f\xbf\xbf");         // U+10FFFF itself
}

TEST(JsonStringBody, AnyBytesGiveAStringThatAReaderParses) {
  std::mt19937 rng(16);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 40);
  for (int k = 0; k < 20000; ++k) {
    std::string text(static_cast<std::size_t>(length(rng)), '\0');
    for (char& c : text) c = static_cast<char>(byte(rng));
    const std::string out = body(text);
    EXPECT_EQ(out.find('<'), std::string::npos);
    std::string back;
    ASSERT_NO_THROW(back = nlohmann::json::parse("\"" + out + "\"").get<std::string>()) << k;
    // valid text comes back as it was
    bool ascii = true;
    for (unsigned char c : text) ascii = ascii && c < 0x80;
    if (ascii) {
      EXPECT_EQ(back, text) << k;
    }
  }
}

// ---- `pedgait view RUN_DIR` reads the log as export-mcap and compare do

namespace fs = std::filesystem;

// `pedgait view DIR` as the command line runs it: its exit code (0: done)
int view_command(const fs::path& dir) {
  CLI::App app;
  app.require_subcommand(1);
  add_all_commands(app);
  try {
    app.parse("view " + dir.string(), false);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code();
  }
  return 0;
}

// A viewer page of our own (the data element is all the command needs), named by
// PEDGAIT_VIEWER_HTML while it lives.
class OwnViewerPage {
 public:
  explicit OwnViewerPage(const TempDir& dir)
      : page_(dir.write("viewer.html",
                        R"(<html><script type="application/json" id="pedgait-data">null</script>)")),
        env_("PEDGAIT_VIEWER_HTML", page_.c_str()) {}

 private:
  std::string page_;
  ScopedEnv env_;
};

TEST(ViewCommand, ALogThatIsNoRunsIsRefusedAndNothingIsWritten) {
  const TempDir dir;
  const OwnViewerPage page(dir);
  const fs::path run = short_run(dir);
  const fs::path log = run / "log.csv", view = run / "view.html";
  std::string text;
  {
    std::ifstream in(log, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  // the run's own folder is viewed
  fs::remove(view);
  EXPECT_EQ(view_command(run), 0);
  EXPECT_TRUE(fs::exists(view));
  const std::string header = text.substr(0, text.find('\n') + 1);
  const struct {
    const char* name;
    std::string log;
    std::string error;
  } cases[] = {
      {"empty", "", log.string() + ":1: header: empty file"},
      {"header only", header, log.string() + ":1: row: no rows after the header"},
      {"cut mid-row", text.substr(0, header.size() + 100), log.string() + ":2: row: has "},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    std::ofstream(log, std::ios::binary | std::ios::trunc) << c.log;
    fs::remove(view);
    std::string message;
    try {
      (void)write_view_html(run, message);
      ADD_FAILURE() << "no error; " << message;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.error, 0), 0u) << e.what();
    }
    EXPECT_EQ(view_command(run), 2);
    EXPECT_FALSE(fs::exists(view));
    for (const auto& f : fs::directory_iterator(run)) {
      EXPECT_EQ(f.path().filename().string().find(".tmp"), std::string::npos) << f.path();
    }
  }
}

// How deep a JSON text nests, brackets in strings not counted
TEST(JsonDepth, CountsTheBracketsOutsideStrings) {
  EXPECT_TRUE(json_nests_within("{\"a\": [1, {\"b\": []}]}", 4));
  EXPECT_FALSE(json_nests_within("{\"a\": [1, {\"b\": []}]}", 3));
  EXPECT_TRUE(json_nests_within("[\"[[[[\", \"\\\"[[[\"]", 1));
  EXPECT_TRUE(json_nests_within("", 0));
  EXPECT_FALSE(json_nests_within(std::string(100000, '[') + std::string(100000, ']')));
  EXPECT_TRUE(json_nests_within(std::string(kMaxJsonDepth, '{')));
}

// A summary.json nested 100 000 deep (200 kB) crashed `pedgait view` (the JSON library's
// dump() recurses once per level): it is refused, the file named, like any broken summary,
// with the exit code of every command's error and no page written.
TEST(ViewCommand, ASummaryNestedTooDeepIsRefused) {
  const TempDir dir;
  const OwnViewerPage page(dir);
  const fs::path run = short_run(dir);
  const fs::path view = run / "view.html";
  std::ofstream(run / "summary.json", std::ios::binary | std::ios::trunc)
      << std::string(100000, '[') << std::string(100000, ']');
  fs::remove(view);
  std::string message;
  EXPECT_FALSE(write_view_html(run, message));
  EXPECT_EQ(message.rfind((run / "summary.json").string() + ": nested deeper than 64", 0), 0u)
      << message;
  EXPECT_EQ(view_command(run), 2);
  EXPECT_FALSE(fs::exists(view));
  // a summary that is not JSON: named with the byte, the same exit code
  std::ofstream(run / "summary.json", std::ios::binary | std::ios::trunc) << "{";
  EXPECT_FALSE(write_view_html(run, message));
  EXPECT_EQ(message, (run / "summary.json").string() +
                         ": not valid JSON at byte 2 (written by `pedgait run`?)");
  EXPECT_EQ(view_command(run), 2);
  EXPECT_FALSE(fs::exists(view));
}

}  // namespace
}  // namespace pedgait::cli
