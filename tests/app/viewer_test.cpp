// Tests of app/viewer.cpp's JSON string writer: log text inside view.html's <script> element.
// Expected texts by hand from RFC 8259 (the escapes) and RFC 3629 (which byte sequences are
// UTF-8); every output is also parsed back by nlohmann::json, a reader that is not ours.
#include "viewer.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <string>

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
    if (ascii) EXPECT_EQ(back, text) << k;
  }
}

}  // namespace
}  // namespace pedgait::cli
