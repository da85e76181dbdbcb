// The request heads the gate of `pedgait serve` reads and checks (app/request_head.cpp). The
// server under attack, end to end, is tests/app/serve_test.mjs.
#include "request_head.hpp"

#include <gtest/gtest.h>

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
      "GET /api/status HTTP/1.1\nHost: a\r\n\r\n",               // bare LF
      "GET /api/status HTTP/1.1\r\nHost: a\r\n folded\r\n\r\n",  // obsolete line folding
      "GET /api/%73tream HTTP/1.1\r\nHost: a\r\n\r\n",           // an escape the router decodes
      "GET http://127.0.0.1/api/stream HTTP/1.1\r\nHost: a\r\n\r\n",  // absolute form
      "GET  /api/status HTTP/1.1\r\nHost: a\r\n\r\n",                 // two spaces
      "GET /api/status HTTP/2.0\r\nHost: a\r\n\r\n",
      "GET /api/status HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n",  // Host twice
      "POST /api/command HTTP/1.1\r\nHost: a\r\nContent-Length: 2\r\ncontent-length: 2\r\n\r\n",
      "GET / HTTP/1.1\r\nHost: a\r\nRange: bytes=0-9\r\nRange: bytes=0-,0-\r\n\r\n",  // Range twice
      "GET /api/status HTTP/1.1\r\nHost : a\r\n\r\n",  // space before the colon
      "GET /api/status HTTP/1.1\r\n: a\r\n\r\n",
      "GET /api/status HTTP/1.1\r\nHost: a\r\n",  // no empty line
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

// The status a head's body headers get from plan_body (0: admitted), with a 4 KB limit.
int body_status(const std::string& text, BodyPlan& plan) {
  RequestHead head;
  EXPECT_FALSE(parse_request_head(text, head)) << text;
  const std::optional<Refusal> refusal = plan_body(head, 4096, plan);
  return refusal ? refusal->status : 0;
}

TEST(PlanBody, RefusesBeforeTheBodyIsRead) {
  const std::string post = "POST /api/command HTTP/1.1\r\nHost: a\r\n";
  BodyPlan plan;
  EXPECT_EQ(body_status(post + "Content-Length: 300000000\r\n\r\n", plan), 413);
  EXPECT_EQ(body_status(post + "Content-Length: 99999999999999999999999\r\n\r\n", plan), 413);
  EXPECT_EQ(body_status(post + "Content-Length: 4097\r\n\r\n", plan), 413);
  EXPECT_EQ(body_status(post + "Content-Length: 12\r\nContent-Encoding: gzip\r\n\r\n", plan), 415);
  EXPECT_EQ(body_status(post + "Content-Length: 12\r\nContent-Encoding: br\r\n\r\n", plan), 415);
  EXPECT_EQ(body_status(post + "Transfer-Encoding: chunked\r\n\r\n", plan), 411);
  EXPECT_EQ(body_status(post + "\r\n", plan), 411);  // httplib would read until the client closes
  EXPECT_EQ(body_status(post + "Content-Length: -1\r\n\r\n", plan), 400);
  EXPECT_EQ(body_status(post + "Content-Length: 2\r\nExpect: later\r\n\r\n", plan), 417);
  EXPECT_EQ(body_status("GET /api/status HTTP/1.1\r\nHost: a\r\nContent-Length: 2\r\n\r\n", plan),
            400);  // a body httplib would not read, then take for the next request
}

TEST(PlanBody, AdmitsSmallBodies) {
  const std::string post = "POST /api/command HTTP/1.1\r\nHost: a\r\n";
  BodyPlan plan;
  EXPECT_EQ(body_status(post + "Content-Length: 4096\r\nContent-Encoding: identity\r\n\r\n", plan),
            0);
  EXPECT_EQ(plan.bytes, 4096u);
  EXPECT_FALSE(plan.send_continue);
  EXPECT_EQ(body_status(post + "Content-Length: 16\r\nExpect: 100-continue\r\n\r\n", plan), 0);
  EXPECT_EQ(plan.bytes, 16u);
  EXPECT_TRUE(plan.send_continue);
  BodyPlan none;
  EXPECT_EQ(body_status("GET /api/status HTTP/1.1\r\nHost: a\r\n\r\n", none), 0);
  EXPECT_EQ(none.bytes, 0u);
}

// The status a head's Range gets from check_ranges (0: admitted).
int range_status(const std::string& range) {
  RequestHead head;
  const std::string text = "GET / HTTP/1.1\r\nHost: a\r\nRange: " + range + "\r\n\r\n";
  EXPECT_FALSE(parse_request_head(text, head)) << text;
  const std::optional<Refusal> refusal = check_ranges(head);
  return refusal ? refusal->status : 0;
}

// httplib would answer each with a multipart body built in memory, a copy of the page per range
TEST(CheckRanges, RefusesMoreThanOneRange) {
  std::string thousand = "bytes=0-";
  for (int i = 1; i < 1000; ++i) thousand += ",0-";
  for (const std::string& range : {std::string("bytes=0-9,20-29"), std::string("bytes=0-, 0-"),
                                   std::string("bytes=-5,0-"), thousand}) {
    EXPECT_EQ(range_status(range), 416) << range;
  }
  EXPECT_EQ(refusal_response({416, "x\n"}).rfind("HTTP/1.1 416 Range Not Satisfiable\r\n", 0), 0u);
}

TEST(CheckRanges, AdmitsOneRangeOrNone) {
  for (const char* range : {"bytes=0-9", "bytes=100-", "bytes=-500", "bytes=abc"}) {
    EXPECT_EQ(range_status(range), 0) << range;  // httplib answers 206, or 416 for "abc"
  }
  RequestHead head;
  EXPECT_FALSE(parse_request_head("GET / HTTP/1.1\r\nHost: a\r\n\r\n", head));
  EXPECT_FALSE(check_ranges(head));
}

TEST(RefusalResponse, ClosesTheConnection) {
  const std::string r = refusal_response({413, "too large\n"});
  EXPECT_EQ(r.rfind("HTTP/1.1 413 Content Too Large\r\n", 0), 0u);
  EXPECT_NE(r.find("\r\nConnection: close\r\n"), std::string::npos);
  EXPECT_NE(r.find("\r\nContent-Length: 10\r\n"), std::string::npos);
  EXPECT_EQ(r.substr(r.size() - 10), "too large\n");
}

// ---- request bodies: a key given twice is refused, as the YAML readers refuse it

TEST(ParseJsonBody, AKeyGivenTwiceIsRefusedByName) {
  const JsonBody body = parse_json_body(R"({"v": 0.3, "w": 0, "v": 0.5})");
  EXPECT_EQ(body.error, R"(the key "v" is given twice)");
  EXPECT_TRUE(body.value.is_null());
  // in an object inside another too, and a key that needs escaping stays one line
  EXPECT_EQ(parse_json_body(R"({"a": {"x": 1, "x": 2}, "w": 0})").error,
            R"(the key "x" is given twice)");
  EXPECT_EQ(parse_json_body("{\"a\\n\": 1, \"a\\u000a\": 2}").error,
            R"(the key "a\n" is given twice)");
}

TEST(ParseJsonBody, TheSameKeyInDifferentObjectsIsFine) {
  for (const char* text : {R"({"v": 0.3, "w": 0})", R"({"a": {"x": 1}, "b": {"x": 2}, "x": 3})",
                           R"([{"v": 1}, {"v": 2}])", R"({"gait": "trot"})", "{}"}) {
    const JsonBody body = parse_json_body(text);
    EXPECT_EQ(body.error, "") << text;
    EXPECT_EQ(body.value, nlohmann::json::parse(text)) << text;
  }
}

TEST(ParseJsonBody, TextThatIsNotJsonIsNull) {
  for (const char* text : {"", "{", R"({"v": 0.3,})", "v=0.3"}) {
    const JsonBody body = parse_json_body(text);
    EXPECT_EQ(body.error, "") << text;
    EXPECT_TRUE(body.value.is_null()) << text;
  }
}

}  // namespace
}  // namespace pedgait::cli
