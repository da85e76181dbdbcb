// A request's line and headers as the gate of `pedgait serve` reads them (guarded_server.hpp),
// the checks of its body's headers, and the gate's refusals.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pedgait::cli {

// The request line and headers of a request, as the gate parsed them.
struct RequestHead {
  std::string method;
  std::string target;                                        // as sent
  std::string path;                                          // target up to '?'
  std::vector<std::pair<std::string, std::string>> headers;  // names in lower case

  // The value of header `lower_name`, or null when absent.
  const std::string* header(std::string_view lower_name) const;
};

// Why a request is answered by the gate instead of a handler.
struct Refusal {
  int status;
  std::string message;  // the plain-text body
};

// Parses a request head (up to and including the blank line); a refusal (400) when it is not
// HTTP/1.x as this server reads it: CRLF line ends, no folded lines, a path without escapes,
// Host, Origin, Range and the body's headers at most once.
std::optional<Refusal> parse_request_head(std::string_view text, RequestHead& head);

// The check of a head's Range: at most one range (else 416). httplib answers several ranges with
// a multipart body it builds in memory, a copy of the bytes of each range: 1000 ranges of the
// whole page (672 KB) in a 3 KB request made a 672 MB answer. The page never asks for ranges.
std::optional<Refusal> check_ranges(const RequestHead& head);

// How much body follows a head.
struct BodyPlan {
  std::size_t bytes = 0;
  bool send_continue = false;  // the client waits for "100 Continue" (Expect)
};

// The checks of a head's body headers, before any of the body is read: no Transfer-Encoding
// (411), no Content-Encoding but identity (415), a Content-Length of at most max_body_bytes (413),
// one for every method whose body httplib reads (411), none for the others (400).
std::optional<Refusal> plan_body(const RequestHead& head, std::size_t max_body_bytes,
                                 BodyPlan& plan);

// A request body's JSON: `value` null when the text is not JSON. A key given twice in one object
// is refused as the YAML readers refuse it ({"v": 0.3, "w": 0, "v": 0.5} is no command): `error`
// names the key ("the key \"v\" is given twice") and `value` is null; else `error` is empty.
struct JsonBody {
  nlohmann::json value;
  std::string error;
};
JsonBody parse_json_body(std::string_view text);

// The whole HTTP/1.1 answer of a refusal, closing the connection.
std::string refusal_response(const Refusal& refusal);

}  // namespace pedgait::cli
