// Request heads as the gate of `pedgait serve` reads and checks them (request_head.hpp).
#include "request_head.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <set>

namespace pedgait::cli {
namespace {

char lower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return lower(x) == lower(y); });
}

// a token character of RFC 9110 §5.6.2 (header names, methods)
bool is_tchar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         (c != '\0' && std::strchr("!#$%&'*+-.^_`|~", c) != nullptr);
}

const char* reason_phrase(int status) {
  switch (status) {
    case 400:
      return "Bad Request";
    case 403:
      return "Forbidden";
    case 404:
      return "Not Found";
    case 408:
      return "Request Timeout";
    case 411:
      return "Length Required";
    case 413:
      return "Content Too Large";
    case 415:
      return "Unsupported Media Type";
    case 416:
      return "Range Not Satisfiable";
    case 417:
      return "Expectation Failed";
    case 431:
      return "Request Header Fields Too Large";
    case 503:
      return "Service Unavailable";
    default:
      return "Error";
  }
}

Refusal bad_request(const std::string& why) {
  return {400, "bad request: " + why + "\n"};
}

// The methods whose body httplib reads (httplib's expect_content): without a Content-Length it
// would read until the client closes.
bool reads_body(std::string_view method) {
  return method == "POST" || method == "PUT" || method == "PATCH" || method == "PRI" ||
         method == "DELETE";
}

}  // namespace

const std::string* RequestHead::header(std::string_view lower_name) const {
  for (const auto& [name, value] : headers)
    if (name == lower_name) return &value;
  return nullptr;
}

std::optional<Refusal> parse_request_head(std::string_view text, RequestHead& head) {
  head = {};
  std::size_t pos = 0;
  bool request_line = true;
  for (;;) {
    const std::size_t eol = text.find("\r\n", pos);
    if (eol == std::string_view::npos) return bad_request("head does not end with an empty line");
    const std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 2;
    if (line.find_first_of(std::string_view("\r\n\0", 3)) != std::string_view::npos)
      return bad_request("line ends must be CRLF");
    if (request_line) {
      // METHOD SP target SP HTTP/1.x
      const std::size_t sp1 = line.find(' ');
      const std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
      if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos)
        return bad_request("request line is not METHOD TARGET VERSION");
      head.method = line.substr(0, sp1);
      head.target = line.substr(sp1 + 1, sp2 - sp1 - 1);
      const std::string_view version = line.substr(sp2 + 1);
      if (head.method.empty() || !std::all_of(head.method.begin(), head.method.end(), is_tchar))
        return bad_request("method");
      if (version != "HTTP/1.1" && version != "HTTP/1.0") return bad_request("HTTP version");
      // a path exactly as the router sees it: no escapes to decode, no absolute form
      if (head.target.empty() || head.target.front() != '/' ||
          head.target.find('%') != std::string::npos ||
          std::any_of(head.target.begin(), head.target.end(),
                      [](char c) { return static_cast<unsigned char>(c) <= ' ' || c == 0x7f; }))
        return bad_request("target");
      head.path = head.target.substr(0, head.target.find('?'));
      request_line = false;
      continue;
    }
    if (line.empty()) break;
    if (line.front() == ' ' || line.front() == '\t') return bad_request("folded header line");
    const std::size_t colon = line.find(':');
    if (colon == 0 || colon == std::string_view::npos ||
        !std::all_of(line.begin(), line.begin() + static_cast<std::ptrdiff_t>(colon), is_tchar))
      return bad_request("header line");
    std::string name(line.substr(0, colon));
    std::transform(name.begin(), name.end(), name.begin(), lower);
    std::string_view value = line.substr(colon + 1);
    while (!value.empty() && (value.front() == ' ' || value.front() == '\t'))
      value.remove_prefix(1);
    while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) value.remove_suffix(1);
    // a header that decides where the request goes or how long it or its answer is: once
    static constexpr std::array<std::string_view, 6> kOnce = {
        "host", "origin", "range", "content-length", "transfer-encoding", "content-encoding"};
    if (std::find(kOnce.begin(), kOnce.end(), name) != kOnce.end() && head.header(name))
      return bad_request(name + " twice");
    head.headers.emplace_back(std::move(name), value);
  }
  if (pos != text.size()) return bad_request("bytes after the head");
  return std::nullopt;
}

std::optional<Refusal> plan_body(const RequestHead& head, std::size_t max_body_bytes,
                                 BodyPlan& plan) {
  if (head.header("transfer-encoding"))
    return Refusal{411, "a request body needs a Content-Length (no chunked bodies)\n"};
  if (const std::string* coding = head.header("content-encoding");
      coding && !iequals(*coding, "identity"))
    return Refusal{415, "compressed request bodies are not accepted\n"};
  const std::string* length = head.header("content-length");
  if (!length) {
    if (reads_body(head.method)) return Refusal{411, "a request body needs a Content-Length\n"};
    return std::nullopt;
  }
  if (length->empty() ||
      !std::all_of(length->begin(), length->end(), [](char c) { return c >= '0' && c <= '9'; }))
    return bad_request("Content-Length is not a number");
  const std::string too_large =
      "request body too large (at most " + std::to_string(max_body_bytes) + " bytes)\n";
  if (length->size() > 18) return Refusal{413, too_large};
  const std::size_t bytes = std::stoull(*length);
  if (bytes > max_body_bytes) return Refusal{413, too_large};
  if (bytes > 0 && !reads_body(head.method)) return bad_request(head.method + " with a body");
  plan.bytes = bytes;
  if (const std::string* expect = head.header("expect")) {
    if (!iequals(*expect, "100-continue")) return Refusal{417, "unknown Expect\n"};
    plan.send_continue = bytes > 0;
  }
  return std::nullopt;
}

std::optional<Refusal> check_ranges(const RequestHead& head) {
  // httplib reads the ranges as a list split at commas: without one, at most one range
  const std::string* range = head.header("range");
  if (range && range->find(',') != std::string::npos)
    return Refusal{416, "one range at most (Range: bytes=first-last)\n"};
  return std::nullopt;
}

std::string refusal_response(const Refusal& r) {
  return "HTTP/1.1 " + std::to_string(r.status) + " " + reason_phrase(r.status) +
         "\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: " +
         std::to_string(r.message.size()) +
         "\r\nConnection: close\r\nCache-Control: no-store\r\n\r\n" + r.message;
}

JsonBody parse_json_body(std::string_view text) {
  // the keys of each object open at this point of the parse, innermost last
  std::vector<std::set<std::string>> open;
  std::optional<std::string> twice;
  const nlohmann::json::parser_callback_t check = [&](int, nlohmann::json::parse_event_t event,
                                                      nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start) {
      open.emplace_back();
    } else if (event == E::object_end) {
      if (!open.empty()) open.pop_back();
    } else if (event == E::key && !open.empty() && parsed.is_string()) {
      if (!open.back().insert(parsed.get<std::string>()).second && !twice) {
        twice = parsed.get<std::string>();
      }
    }
    return true;
  };
  JsonBody body;
  body.value = nlohmann::json::parse(text.begin(), text.end(), check, false);
  if (body.value.is_discarded()) {
    body.value = nullptr;
  } else if (twice) {
    body.value = nullptr;
    // the key as a JSON string: quotes and control characters escaped, bytes not UTF-8 replaced
    body.error = "the key " +
                 nlohmann::json(*twice).dump(-1, ' ', false,
                                             nlohmann::json::error_handler_t::replace) +
                 " is given twice";
  }
  return body;
}

}  // namespace pedgait::cli
