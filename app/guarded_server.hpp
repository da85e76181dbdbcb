// An HTTP server for a page on the loopback interface that slow, oversized, compressed or foreign
// requests cannot take away from its operator. cpp-httplib parses, routes and writes the
// responses; this class decides which connections reach its handlers, and when:
//
// - one gate thread reads every connection's request, without blocking and without a worker:
//   the request line and headers (at most max_head_bytes), then the body its Content-Length
//   declares. The whole request must arrive within request_timeout of its first byte (a byte now
//   and then does not extend it); an idle connection waits keep_alive_timeout for its next one.
// - the checks come before a byte of the body is read: the admission callback (Host, Origin),
//   then a body larger than max_body_bytes (413), one without Content-Length or in chunks (411),
//   a compressed one (415), then more than one range asked for (416: httplib would build the
//   multipart answer in memory). Bodies are never decompressed.
// - only a complete, admitted request goes to a worker, of the lane its path belongs to, so that
//   the short requests of one lane (commands, status) never wait behind another's page downloads
//   or event streams. A lane whose workers are busy and whose queue is full answers 503 at once.
// - at most max_connections are open; a new one beyond replaces the connection that has waited
//   longest for a request (idle or incomplete), so a crowd of slow clients cannot lock out a
//   quick one.
// - a request is handed on only while the client takes its answers (unread_answer_bytes), so
//   that a worker's write of a small answer never waits for a client that does not read;
// - a response must be written within response_timeout; an event stream's message within
//   stream_stall_timeout, through a send buffer of stream_send_buffer bytes, and a viewer that
//   stays more than stream_unread_bytes behind (what it was sent and has not read: its advertised
//   TCP window closed by as much) for stream_unread_timeout is dropped.
// - the listening socket has SO_REUSEADDR and not httplib's SO_REUSEPORT: a second server cannot
//   bind its port and take a share of its connections.
#pragma once

#if PEDGAIT_HAVE_HTTPLIB

#include <httplib.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "request_head.hpp"

namespace pedgait::cli {

struct ServerLimits {
  int max_connections = 64;            // open at once, waiting for a request or being served
  double request_timeout = 2.0;        // [s] from a request's first byte to its last (head, body)
  double keep_alive_timeout = 5.0;     // [s] a connection waits for a request's first byte
  int keep_alive_max = 100;            // requests on one connection
  std::size_t max_head_bytes = 16384;  // request line and headers
  std::size_t max_body_bytes = 4096;   // declared Content-Length
  double response_timeout = 5.0;       // [s] to write one answer, from its first write
  std::size_t unread_answer_bytes = 8192;   // of answers queued here, not taken by the client, at
                                            // most when its next request is handed on; else closed
  double stream_stall_timeout = 2.0;        // [s] an event stream's message may wait to be sent
  std::size_t stream_unread_bytes = 16384;  // sent to a viewer and not read by it, at most for
  double stream_unread_timeout = 3.0;       // [s]
  int stream_send_buffer = 16384;           // [bytes] SO_SNDBUF of an event stream's connection
  double refusal_linger = 1.0;  // [s] a refused connection's input is drained, then closed
  std::size_t refusal_drain_bytes = 1 << 20;  // at most this much of it
};

// The application's check of a request's head (Host, Origin, ...): a refusal, or none to admit.
using Admission = std::function<std::optional<Refusal>(const RequestHead&)>;

// What the server tells its operator (a viewer dropped, and why).
using Notice = std::function<void(const std::string&)>;

// The worker threads that serve a set of paths.
struct LaneSpec {
  std::string name;
  std::vector<std::string> paths;  // exact paths; empty: every path no other lane has
  int workers = 1;
  int queue = 16;             // complete requests that may wait for a worker; beyond: 503
  bool event_stream = false;  // its responses are event streams (written message by message)
  std::string busy_message = "server busy\n";
};

class GuardedServer : public httplib::Server {
 public:
  GuardedServer(const ServerLimits& limits, std::vector<LaneSpec> lanes, Admission admit,
                Notice notice = {});
  ~GuardedServer() override;
  GuardedServer(const GuardedServer&) = delete;
  GuardedServer& operator=(const GuardedServer&) = delete;

  // bind_to_port, then a listen backlog of `backlog` (httplib's is 5): 0 once listening, else the
  // errno of the bind or listen that failed (EADDRINUSE: the port has a server already; the
  // socket allows no other to share it), EADDRNOTAVAIL when httplib left none.
  int bind_with_backlog(const std::string& host, int port, int backlog = 128);

  // After listen_after_bind has returned (stop()): closes every connection, joins the threads.
  // Called by the destructor too.
  void shutdown();

  class Impl;

 private:
  // httplib's accept loop hands each new connection here, on its own thread: to the gate.
  bool process_and_close_socket(socket_t sock) override;

  // One request of a connection whose bytes are all in `stream` (httplib's parser and router).
  friend class Impl;
  bool serve_request(httplib::Stream& stream, bool last, bool& client_closes);

  std::unique_ptr<Impl> impl_;
};

}  // namespace pedgait::cli

#endif
