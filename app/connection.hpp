// The connections of GuardedServer (guarded_server.hpp) as its gate and its workers pass them on,
// and what both use to wait and to answer.
#pragma once

#if PEDGAIT_HAVE_HTTPLIB

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "guarded_server.hpp"

namespace pedgait::cli::guarded {

using Clock = std::chrono::steady_clock;

inline Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// poll()'s timeout from now until `t`: at least 0 ms, rounded up
inline int poll_timeout_ms(Clock::time_point t) {
  if (t == Clock::time_point::max()) return -1;
  const auto left = t - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return static_cast<int>(std::min<long long>(ms, INT_MAX));
}

// Best effort, never blocks: the refusals are small enough for any socket buffer.
void send_now(int fd, std::string_view bytes);

class Lane;

// A connection as the gate and the workers hand it to each other; closed when destroyed.
struct Connection {
  enum class State {
    kIdle,      // waiting for the first byte of a request (keep_alive_timeout)
    kRequest,   // reading a request (request_timeout from its first byte)
    kDraining,  // refused: the answer sent, the input read and dropped until refusal_linger
  };

  explicit Connection(int socket) : fd(socket) {}
  ~Connection() {
    if (fd >= 0) ::close(fd);
  }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  int fd;
  std::string in;  // received and not yet taken by httplib: the request, maybe the next one
  int served = 0;  // requests answered
  State state = State::kIdle;
  Clock::time_point deadline;       // of the state
  Clock::time_point waiting_since;  // the longest waiting is dropped first when too many are open
  std::size_t head_size = 0;        // of the request's head once it is complete, else 0
  std::size_t request_size = 0;     // head and body
  std::size_t drained = 0;          // bytes dropped while draining
  Lane* lane = nullptr;             // of the request, once its head is admitted
  bool event_stream = false;        // that lane's responses are event streams
};

// httplib's parser, router and writer on one complete request of `c` (all its bytes received):
// true when the answer was written and the connection may carry the next request. `serve` is
// httplib's process_request (GuardedServer::serve_request); an event stream's drop is told to
// `notice`.
bool answer_request(
    Connection& c, const ServerLimits& limits, const Notice& notice,
    const std::function<bool(httplib::Stream&, bool last, bool& client_closes)>& serve);

}  // namespace pedgait::cli::guarded

#endif
