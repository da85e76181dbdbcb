// The request heads the gate of `pedgait serve` reads (app/guarded_server.cpp). The server under
// attack, end to end, is tests/app/serve_test.mjs.
#include <gtest/gtest.h>

#if PEDGAIT_HAVE_HTTPLIB

#include "guarded_server.hpp"

namespace pedgait::cli {
namespace {

TEST(ParseRequestHead, ReadsMethodPathAndHeaders) {
  RequestHead head;
  const std::string text =
      "POST /api/command?x=1 HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nContent-LENGTH:  16 \r\n"
      "Origin:http://127.0.0.1:8080\r\n\r\n";
  EXPECT_FALSE(parse_request_head(text, head));
  EXPECT_EQ(head.method, "POST");
  EXPECT_EQ(head.target, "/api/command?x=1");
  EXPECT_EQ(head.path, "/api/command");
  ASSERT_NE(head.header("content-length"), nullptr);
  EXPECT_EQ(*head.header("content-length"), "16");  // names in lower case, values trimmed
  EXPECT_EQ(*head.header("origin"), "http://127.0.0.1:8080");
  EXPECT_EQ(head.header("transfer-encoding"), nullptr);
}

// Each of these would let the gate and httplib read a request differently: refused, 400.
TEST(ParseRequestHead, RefusesWhatTheRouterCouldReadOtherwise) {
  const std::vector<std::string> bad = {
      "GET /api/status HTTP/1.1\nHost: a\r\n\r\n",                 // bare LF
      "GET /api/status HTTP/1.1\r\nHost: a\r\n folded\r\n\r\n",    // obsolete line folding
      "GET /api/%73tream HTTP/1.1\r\nHost: a\r\n\r\n",             // an escape the router decodes
      "GET http://127.0.0.1/api/stream HTTP/1.1\r\nHost: a\r\n\r\n",  // absolute form
      "GET  /api/status HTTP/1.1\r\nHost: a\r\n\r\n",              // two spaces
      "GET /api/status HTTP/2.0\r\nHost: a\r\n\r\n",
      "GET /api/status HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n",    // Host twice
      "POST /api/command HTTP/1.1\r\nHost: a\r\nContent-Length: 2\r\ncontent-length: 2\r\n\r\n",
      "GET /api/status HTTP/1.1\r\nHost : a\r\n\r\n",              // space before the colon
      "GET /api/status HTTP/1.1\r\n: a\r\n\r\n",
      "GET /api/status HTTP/1.1\r\nHost: a\r\n",                   // no empty line
  };
  for (const std::string& text : bad) {
    RequestHead head;
    const std::optional<Refusal> refusal = parse_request_head(text, head);
    ASSERT_TRUE(refusal) << text;
    EXPECT_EQ(refusal->status, 400) << text;
  }
}

TEST(ParseRequestHead, AcceptsHttp10AndRepeatedOrdinaryHeaders) {
  RequestHead head;
  EXPECT_FALSE(parse_request_head("GET / HTTP/1.0\r\nAccept: a\r\nAccept: b\r\n\r\n", head));
  EXPECT_EQ(head.path, "/");
  EXPECT_EQ(head.headers.size(), 2u);
  EXPECT_EQ(*head.header("accept"), "a");
}

}  // namespace
}  // namespace pedgait::cli

#endif
