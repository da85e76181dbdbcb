// The stream httplib reads a complete request from and writes its answer to (connection.hpp).
#include "connection.hpp"

#if PEDGAIT_HAVE_HTTPLIB

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <optional>
#include <sstream>

#include "tcp_backlog.hpp"

namespace pedgait::cli::guarded {
namespace {

std::string number_text(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

std::string address_text(const sockaddr_storage& addr, int& port) {
  char text[INET6_ADDRSTRLEN] = "";
  port = -1;
  if (addr.ss_family == AF_INET) {
    const auto& a = reinterpret_cast<const sockaddr_in&>(addr);
    ::inet_ntop(AF_INET, &a.sin_addr, text, sizeof text);
    port = ntohs(a.sin_port);
  } else if (addr.ss_family == AF_INET6) {
    const auto& a = reinterpret_cast<const sockaddr_in6&>(addr);
    ::inet_ntop(AF_INET6, &a.sin6_addr, text, sizeof text);
    port = ntohs(a.sin6_port);
  }
  return text;
}

// What httplib reads a request from and writes its response to: the request's bytes, all
// received by the gate already, and the socket for the response, written against a deadline.
class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(Connection& connection, const ServerLimits& limits, const Notice& notice)
      : c_(connection),
        limits_(limits),
        notice_(notice),
        stall_(seconds(limits.stream_stall_timeout)),
        unread_limit_(limits.stream_unread_bytes),
        unread_timeout_(seconds(limits.stream_unread_timeout)),
        response_timeout_(seconds(limits.response_timeout)) {}

  bool is_readable() const override { return taken_ < c_.request_size; }
  bool is_writable() const override { return wait_writable(write_deadline()); }

  ssize_t read(char* ptr, size_t size) override {
    const std::size_t n = std::min(size, c_.request_size - taken_);
    if (n == 0) return -1;  // httplib asks for more than the request: not served
    std::memcpy(ptr, c_.in.data() + taken_, n);
    taken_ += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    const Clock::time_point deadline = write_deadline();
    std::size_t sent = 0;
    while (sent < size) {
      const ssize_t n = ::send(c_.fd, ptr + sent, size - sent, MSG_DONTWAIT | MSG_NOSIGNAL);
      if (n > 0) {
        sent += static_cast<std::size_t>(n);
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        if (wait_writable(deadline)) continue;
        drop("a message could not be sent for " + number_text(limits_.stream_stall_timeout) + " s");
        return -1;
      } else {
        failed_ = true;  // the client is gone
        return -1;
      }
    }
    if (c_.event_stream && !peer_keeps_up()) {
      drop("it has left more than " + number_text(limits_.stream_unread_bytes / 1024.0) +
           " KB unread for " + number_text(limits_.stream_unread_timeout) + " s");
      return -1;
    }
    return static_cast<ssize_t>(size);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    ::getpeername(c_.fd, reinterpret_cast<sockaddr*>(&addr), &len);
    ip = address_text(addr, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    ::getsockname(c_.fd, reinterpret_cast<sockaddr*>(&addr), &len);
    ip = address_text(addr, port);
  }
  socket_t socket() const override { return c_.fd; }

  std::size_t taken() const { return taken_; }
  bool failed() const { return failed_; }

 private:
  // an event stream's message may wait stall_ to be sent; any other answer has response_timeout_
  // from its first write
  Clock::time_point write_deadline() const {
    if (c_.event_stream) return Clock::now() + stall_;
    if (response_deadline_ == Clock::time_point::min())
      response_deadline_ = Clock::now() + response_timeout_;
    return response_deadline_;
  }

  // An event stream's viewer reads what it is sent: what it holds unread (how far its advertised
  // window has closed since its widest) and what waits here exceed unread_limit_ for no longer
  // than unread_timeout_ (a busy browser falls behind for a moment).
  bool peer_keeps_up() {
    const std::optional<std::uint32_t> window = peer_receive_window(c_.fd);
    if (!window) return true;  // the kernel does not tell: the stall timeout alone
    widest_window_ = std::max(widest_window_, *window);
    const std::size_t unread = widest_window_ - *window + queued_bytes(c_.fd);
    const Clock::time_point now = Clock::now();
    if (unread <= unread_limit_) {
      behind_since_ = Clock::time_point::max();
      return true;
    }
    if (behind_since_ == Clock::time_point::max()) behind_since_ = now;
    return now - behind_since_ <= unread_timeout_;
  }

  // Ends a response the client does not take; an event stream's end is told to the operator.
  void drop(const std::string& why) {
    failed_ = true;
    if (!c_.event_stream || !notice_) return;
    std::string ip;
    int port = 0;
    get_remote_ip_and_port(ip, port);
    notice_("event stream to " + ip + ":" + std::to_string(port) + " dropped: " + why);
  }

  bool wait_writable(Clock::time_point deadline) const {
    for (;;) {
      pollfd p{c_.fd, POLLOUT, 0};
      const int r = ::poll(&p, 1, poll_timeout_ms(deadline));
      if (r > 0) return (p.revents & POLLOUT) != 0 && (p.revents & POLLERR) == 0;
      if (r == 0 || errno != EINTR) return false;
    }
  }

  Connection& c_;
  const ServerLimits& limits_;
  const Notice& notice_;
  const Clock::duration stall_;
  const std::size_t unread_limit_;
  const Clock::duration unread_timeout_;
  Clock::time_point behind_since_ = Clock::time_point::max();  // more than unread_limit_ behind
  const Clock::duration response_timeout_;
  // from the first write: making the answer (httplib compresses the page, seconds under load)
  // does not count
  mutable Clock::time_point response_deadline_ = Clock::time_point::min();
  std::uint32_t widest_window_ = 0;  // the peer's advertised window at its widest [bytes]
  std::size_t taken_ = 0;
  bool failed_ = false;
};

}  // namespace

void send_now(int fd, std::string_view bytes) {
  (void)::send(fd, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
}

bool answer_request(
    Connection& c, const ServerLimits& limits, const Notice& notice,
    const std::function<bool(httplib::Stream&, bool last, bool& client_closes)>& serve) {
  if (c.event_stream) {
    const int size = limits.stream_send_buffer;
    ::setsockopt(c.fd, SOL_SOCKET, SO_SNDBUF, &size, sizeof size);
  }
  const bool last = c.served + 1 >= limits.keep_alive_max;
  bool client_closes = false;
  ConnectionStream stream(c, limits, notice);
  const bool ok = serve(stream, last, client_closes);
  ++c.served;
  if (!ok || stream.failed() || stream.taken() != c.request_size || last || client_closes ||
      c.event_stream)
    return false;
  c.in.erase(0, stream.taken());
  return true;
}

}  // namespace pedgait::cli::guarded

#endif
