// The gate and the lanes of GuardedServer (guarded_server.hpp).
#include "guarded_server.hpp"

#if PEDGAIT_HAVE_HTTPLIB

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "connection.hpp"
#include "tcp_backlog.hpp"

namespace pedgait::cli {
namespace guarded {

// httplib's accept loop calls each task at once, on its own thread: the task only hands the
// connection to the gate (GuardedServer::process_and_close_socket).
class InlineQueue final : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> fn) override { fn(); }
  void shutdown() override {}
};

// The worker threads of one lane and the complete requests waiting for them.
class Lane {
 public:
  Lane(LaneSpec spec, GuardedServer::Impl& impl) : spec_(std::move(spec)), impl_(impl) {}
  ~Lane() { stop(); }
  Lane(const Lane&) = delete;
  Lane& operator=(const Lane&) = delete;

  const LaneSpec& spec() const { return spec_; }

  void start() {
    for (int i = 0; i < spec_.workers; ++i) threads_.emplace_back([this] { work(); });
  }

  // Takes a connection whose request is complete; false (the connection left as it was) when
  // every worker is busy and the queue is full.
  bool offer(std::unique_ptr<Connection>& c) {
    std::lock_guard lock(mutex_);
    if (stopping_ || static_cast<int>(queue_.size()) >= idle_ + spec_.queue) return false;
    queue_.push_back(std::move(c));
    ready_.notify_one();
    return true;
  }

  // Ends the workers once their requests are answered; closes the queued connections.
  void stop() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
      queue_.clear();
    }
    ready_.notify_all();
    for (std::thread& t : threads_) t.join();
    threads_.clear();
  }

 private:
  void work();

  const LaneSpec spec_;
  GuardedServer::Impl& impl_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::unique_ptr<Connection>> queue_;
  int idle_ = 0;  // workers waiting for a request
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

// The gate: one thread reads every connection's requests (see guarded_server.hpp).
class Gate {
 public:
  Gate(const ServerLimits& limits, GuardedServer::Impl& impl);
  ~Gate();
  Gate(const Gate&) = delete;
  Gate& operator=(const Gate&) = delete;

  void start() {
    thread_ = std::thread([this] { run(); });
  }
  void stop();

  // From the accept thread: a new connection.
  void admit(int fd);
  // From a worker: a connection whose request is answered, to wait for its next one.
  void readmit(std::unique_ptr<Connection> c);

 private:
  enum class Next { kKeep, kHandedOn, kClose };

  void run();
  void take_new(Clock::time_point now);
  void wait_for_request(Connection& c, Clock::time_point now);
  Next on_input(std::unique_ptr<Connection>& c, Clock::time_point now);
  std::optional<Refusal> on_head(Connection& c);
  Next refuse(Connection& c, const Refusal& refusal, Clock::time_point now);
  bool drop_longest_waiting();
  void wake();

  const ServerLimits limits_;
  GuardedServer::Impl& impl_;
  int wake_fd_;
  std::thread thread_;
  std::mutex mutex_;  // the hand-over from other threads:
  std::vector<int> new_fds_;
  std::vector<std::unique_ptr<Connection>> returned_;
  bool stopping_ = false;
  std::vector<std::unique_ptr<Connection>> connections_;  // the gate thread's own
};

}  // namespace guarded

using guarded::Clock;
using guarded::Connection;
using guarded::Gate;
using guarded::Lane;

class GuardedServer::Impl {
 public:
  Impl(GuardedServer& server, const ServerLimits& limits, std::vector<LaneSpec> lanes,
       Admission admit, Notice notice)
      : server_(server),
        limits_(limits),
        admit_(std::move(admit)),
        notice_(std::move(notice)),
        gate_(limits, *this) {
    for (LaneSpec& spec : lanes) lanes_.push_back(std::make_unique<Lane>(std::move(spec), *this));
    for (auto& lane : lanes_) lane->start();
    gate_.start();
  }

  void shutdown() {
    if (stopped_) return;
    stopped_ = true;
    // the workers first: the connections they give back go to a gate still running
    for (auto& lane : lanes_) lane->stop();
    gate_.stop();
  }

  const ServerLimits& limits() const { return limits_; }
  std::optional<Refusal> admit(const RequestHead& head) const {
    return admit_ ? admit_(head) : std::nullopt;
  }
  Gate& gate() { return gate_; }
  int in_service() const { return in_service_; }

  // The lane serving `path`: the one that lists it, else the first that lists nothing.
  Lane* lane_for(const std::string& path) {
    Lane* fallback = nullptr;
    for (auto& lane : lanes_) {
      const auto& paths = lane->spec().paths;
      if (std::find(paths.begin(), paths.end(), path) != paths.end()) return lane.get();
      if (paths.empty() && !fallback) fallback = lane.get();
    }
    return fallback;
  }

  // Hands a complete request to its lane; false when the lane is busy.
  bool hand_on(Lane& lane, std::unique_ptr<Connection>& c) {
    ++in_service_;
    if (lane.offer(c)) return true;
    --in_service_;
    return false;
  }

  // On a worker: answers the connection's request, then gives the connection back to the gate
  // or closes it.
  void serve(std::unique_ptr<Connection> c) {
    bool again = false;
    try {
      again =
          answer_request(*c, limits_, notice_, [this](httplib::Stream& s, bool last, bool& closes) {
            return server_.serve_request(s, last, closes);
          });
    } catch (...) {
      again = false;  // the connection closes; the server goes on
    }
    if (again) gate_.readmit(std::move(c));
    c.reset();
    --in_service_;
  }

 private:
  GuardedServer& server_;
  const ServerLimits limits_;
  const Admission admit_;
  const Notice notice_;
  std::vector<std::unique_ptr<Lane>> lanes_;
  Gate gate_;
  std::atomic<int> in_service_{0};  // connections queued in a lane or being served
  bool stopped_ = false;
};

namespace guarded {

void Lane::work() {
  for (;;) {
    std::unique_ptr<Connection> c;
    {
      std::unique_lock lock(mutex_);
      ++idle_;
      ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      --idle_;
      if (stopping_) return;
      c = std::move(queue_.front());
      queue_.pop_front();
    }
    impl_.serve(std::move(c));
  }
}

Gate::Gate(const ServerLimits& limits, GuardedServer::Impl& impl)
    : limits_(limits), impl_(impl), wake_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (wake_fd_ < 0)
    throw std::runtime_error("serve: eventfd: " + std::string(std::strerror(errno)));
}

Gate::~Gate() {
  stop();
  ::close(wake_fd_);
}

void Gate::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  for (int fd : new_fds_) ::close(fd);
  new_fds_.clear();
  returned_.clear();
  connections_.clear();
}

void Gate::wake() {
  const std::uint64_t one = 1;
  (void)::write(wake_fd_, &one, sizeof one);
}

void Gate::admit(int fd) {
  {
    std::lock_guard lock(mutex_);
    // a bounded hand-over: when the gate cannot keep up, the newest are refused at once
    if (!stopping_ && static_cast<int>(new_fds_.size()) < limits_.max_connections) {
      new_fds_.push_back(fd);
      fd = -1;
    }
  }
  if (fd >= 0) {
    send_now(fd, refusal_response({503, "server busy\n"}));
    ::close(fd);
    return;
  }
  wake();
}

void Gate::readmit(std::unique_ptr<Connection> c) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;  // closes it
    returned_.push_back(std::move(c));
  }
  wake();
}

void Gate::wait_for_request(Connection& c, Clock::time_point now) {
  c.head_size = c.request_size = 0;
  c.lane = nullptr;
  c.event_stream = false;
  c.waiting_since = now;
  if (c.in.empty()) {
    c.state = Connection::State::kIdle;
    c.deadline = now + seconds(limits_.keep_alive_timeout);
  } else {  // the next request came with the last one
    c.state = Connection::State::kRequest;
    c.deadline = now + seconds(limits_.request_timeout);
  }
}

// Drops the connection that has waited longest for a request; false when the gate has none.
bool Gate::drop_longest_waiting() {
  if (connections_.empty()) return false;
  const auto oldest = std::min_element(
      connections_.begin(), connections_.end(),
      [](const auto& a, const auto& b) { return a->waiting_since < b->waiting_since; });
  connections_.erase(oldest);
  return true;
}

void Gate::take_new(Clock::time_point now) {
  std::vector<int> fds;
  std::vector<std::unique_ptr<Connection>> returned;
  {
    std::lock_guard lock(mutex_);
    fds.swap(new_fds_);
    returned.swap(returned_);
  }
  for (auto& c : returned) {
    wait_for_request(*c, now);
    connections_.push_back(std::move(c));
    if (!connections_.back()->in.empty() && on_input(connections_.back(), now) != Next::kKeep) {
      if (connections_.back()) connections_.back().reset();
      connections_.pop_back();
    }
  }
  for (int fd : fds) {
    while (static_cast<int>(connections_.size()) + impl_.in_service() >= limits_.max_connections &&
           drop_longest_waiting()) {
    }
    if (static_cast<int>(connections_.size()) + impl_.in_service() >= limits_.max_connections) {
      send_now(fd, refusal_response({503, "server busy: too many connections\n"}));
      ::close(fd);
      continue;
    }
    const int on = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
    auto c = std::make_unique<Connection>(fd);
    wait_for_request(*c, now);
    connections_.push_back(std::move(c));
  }
}

Gate::Next Gate::refuse(Connection& c, const Refusal& refusal, Clock::time_point now) {
  send_now(c.fd, refusal_response(refusal));
  ::shutdown(c.fd, SHUT_WR);
  c.in.clear();
  c.in.shrink_to_fit();
  // read what the client still sends for a moment, so that it sees the answer (a close with
  // unread input would reset the connection), then close
  c.state = Connection::State::kDraining;
  c.deadline = now + seconds(limits_.refusal_linger);
  c.waiting_since = now;
  c.drained = 0;
  return Next::kKeep;
}

// The checks of a complete head, before any of its body is read.
std::optional<Refusal> Gate::on_head(Connection& c) {
  RequestHead head;
  if (std::optional<Refusal> r =
          parse_request_head(std::string_view(c.in.data(), c.head_size), head))
    return r;
  // Host and Origin first, then the size and form of the body, then the ranges asked for
  if (std::optional<Refusal> r = impl_.admit(head)) return r;
  BodyPlan body;
  if (std::optional<Refusal> r = plan_body(head, limits_.max_body_bytes, body)) return r;
  if (std::optional<Refusal> r = check_ranges(head)) return r;
  c.lane = impl_.lane_for(head.path);
  if (!c.lane) return Refusal{404, "not found\n"};
  c.request_size = c.head_size + body.bytes;
  c.event_stream = c.lane->spec().event_stream;
  if (body.send_continue && c.in.size() < c.request_size)
    send_now(c.fd, "HTTP/1.1 100 Continue\r\n\r\n");
  return std::nullopt;
}

Gate::Next Gate::on_input(std::unique_ptr<Connection>& c, Clock::time_point now) {
  std::array<char, 4096> buf;
  if (c->state == Connection::State::kDraining) {
    for (;;) {
      const ssize_t n = ::recv(c->fd, buf.data(), buf.size(), MSG_DONTWAIT);
      if (n > 0) {
        c->drained += static_cast<std::size_t>(n);
        if (c->drained >= limits_.refusal_drain_bytes) return Next::kClose;
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) ? Next::kKeep : Next::kClose;
    }
  }
  for (;;) {
    // the head up to max_head_bytes; then no more than the body it declares
    const std::size_t limit = c->head_size == 0 ? limits_.max_head_bytes : c->request_size;
    bool received = false;
    if (c->in.size() < limit) {
      const std::size_t room = std::min(limit - c->in.size(), buf.size());
      const ssize_t n = ::recv(c->fd, buf.data(), room, MSG_DONTWAIT);
      if (n == 0) return Next::kClose;  // the client closed
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return Next::kClose;
      if (n > 0) {
        if (c->state == Connection::State::kIdle) {
          // a request's first byte: the whole of it must follow within request_timeout
          c->state = Connection::State::kRequest;
          c->deadline = now + seconds(limits_.request_timeout);
        }
        c->in.append(buf.data(), static_cast<std::size_t>(n));
        received = true;
      }
    }
    if (c->head_size == 0) {
      const std::size_t end = c->in.find("\r\n\r\n");
      if (end == std::string::npos || end + 4 > limits_.max_head_bytes) {
        if (c->in.size() >= limits_.max_head_bytes)
          return refuse(*c, {431, "request head too large\n"}, now);
        if (received) continue;
        return Next::kKeep;  // more to come
      }
      c->head_size = end + 4;
      if (std::optional<Refusal> r = on_head(*c)) return refuse(*c, *r, now);
      continue;  // the body, if any
    }
    if (c->in.size() < c->request_size) {
      if (received) continue;
      return Next::kKeep;  // more of the body to come
    }
    // complete: to a worker of its lane, unless the client leaves its answers unread (pipelined
    // requests, its window closed): the worker's write would have to wait for it
    if (queued_bytes(c->fd) > limits_.unread_answer_bytes) return Next::kClose;
    Lane& lane = *c->lane;
    if (impl_.hand_on(lane, c)) return Next::kHandedOn;
    return refuse(*c, {503, lane.spec().busy_message}, now);
  }
}

void Gate::run() {
  std::vector<pollfd> fds;
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    take_new(Clock::now());
    fds.assign(1, pollfd{wake_fd_, POLLIN, 0});
    Clock::time_point next = Clock::time_point::max();
    for (const auto& c : connections_) {
      fds.push_back(pollfd{c->fd, POLLIN, 0});
      next = std::min(next, c->deadline);
    }
    if (::poll(fds.data(), fds.size(), poll_timeout_ms(next)) < 0 && errno != EINTR) return;
    if (fds[0].revents) {
      std::uint64_t count;
      (void)::read(wake_fd_, &count, sizeof count);
    }
    const Clock::time_point now = Clock::now();
    for (std::size_t i = 0; i < connections_.size(); ++i) {
      std::unique_ptr<Connection>& c = connections_[i];
      Next next_step = Next::kKeep;
      if (fds[i + 1].revents) next_step = on_input(c, now);
      if (next_step == Next::kKeep && now >= c->deadline) {
        // a request not complete in time is answered 408; an idle or refused one just closed
        if (c->state == Connection::State::kRequest)
          send_now(c->fd, refusal_response({408, "request not complete in time\n"}));
        next_step = Next::kClose;
      }
      if (next_step == Next::kClose) c.reset();
    }
    std::erase_if(connections_, [](const auto& c) { return !c; });
  }
}

}  // namespace guarded

GuardedServer::GuardedServer(const ServerLimits& limits, std::vector<LaneSpec> lanes,
                             Admission admit, Notice notice) {
  new_task_queue = [] { return new guarded::InlineQueue; };
  // SO_REUSEADDR only: httplib's default, SO_REUSEPORT, let a second server bind the same port
  // and the kernel split the connections between the two (two robots behind one address)
  set_socket_options([](socket_t sock) {
    const int on = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  });
  set_keep_alive_max_count(static_cast<std::size_t>(limits.keep_alive_max));
  set_keep_alive_timeout(static_cast<time_t>(std::ceil(limits.keep_alive_timeout)));
  set_payload_max_length(limits.max_body_bytes);
  impl_ =
      std::make_unique<Impl>(*this, limits, std::move(lanes), std::move(admit), std::move(notice));
}

GuardedServer::~GuardedServer() {
  shutdown();
}

void GuardedServer::shutdown() {
  impl_->shutdown();
}

int GuardedServer::bind_with_backlog(const std::string& host, int port, int backlog) {
  // httplib's bind_to_port leaves the errno of the bind that failed
  errno = 0;
  if (!bind_to_port(host, port)) return errno != 0 ? errno : EADDRNOTAVAIL;
  // what a client may have sent and the gate not read yet, in the kernel (inherited by every
  // connection; Linux's default grows to tcp_rmem's maximum, 32 MB here)
  const int receive_buffer =
      static_cast<int>(4 * (impl_->limits().max_head_bytes + impl_->limits().max_body_bytes));
  ::setsockopt(svr_sock_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
  // httplib listens with a backlog of 5: a burst of connections would wait for SYN retries
  return ::listen(svr_sock_, backlog) == 0 ? 0 : errno;
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
  impl_->gate().admit(sock);
  return true;
}

bool GuardedServer::serve_request(httplib::Stream& stream, bool last, bool& client_closes) {
  // the gate has sent "100 Continue" when the client expected it
  return process_request(stream, last, client_closes,
                         [](httplib::Request& req) { req.headers.erase("Expect"); });
}

}  // namespace pedgait::cli

#endif
