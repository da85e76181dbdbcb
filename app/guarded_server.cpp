// The gate, the lanes and the connection stream of GuardedServer (guarded_server.hpp).
#include "guarded_server.hpp"

#include "tcp_backlog.hpp"

#if PEDGAIT_HAVE_HTTPLIB

#include <arpa/inet.h>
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
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace pedgait::cli {
namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// poll()'s timeout from now until `t`: at least 0 ms, rounded up
int poll_timeout_ms(Clock::time_point t) {
  if (t == Clock::time_point::max()) return -1;
  const auto left = t - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return static_cast<int>(std::min<long long>(ms, INT_MAX));
}

char lower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return lower(x) == lower(y);
         });
}

// a token character of RFC 9110 §5.6.2 (header names, methods)
bool is_tchar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::strchr("!#$%&'*+-.^_`|~", c) != nullptr;
}

const char* reason_phrase(int status) {
  switch (status) {
    case 400: return "Bad Request";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 408: return "Request Timeout";
    case 411: return "Length Required";
    case 413: return "Content Too Large";
    case 415: return "Unsupported Media Type";
    case 417: return "Expectation Failed";
    case 431: return "Request Header Fields Too Large";
    case 503: return "Service Unavailable";
    default: return "Error";
  }
}

std::string refusal_response(const Refusal& r) {
  return "HTTP/1.1 " + std::to_string(r.status) + " " + reason_phrase(r.status) +
         "\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: " +
         std::to_string(r.message.size()) +
         "\r\nConnection: close\r\nCache-Control: no-store\r\n\r\n" + r.message;
}

// Best effort, never blocks: the refusals are small enough for any socket buffer.
void send_now(int fd, std::string_view bytes) {
  (void)::send(fd, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
}

std::string number_text(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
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

// How much body follows a head, once its headers allow it to be read.
struct BodyPlan {
  std::size_t bytes = 0;
  bool send_continue = false;  // the client waits for "100 Continue" (Expect)
};

std::optional<Refusal> plan_body(const RequestHead& head, const ServerLimits& limits,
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
  if (length->empty() || !std::all_of(length->begin(), length->end(),
                                      [](char c) { return c >= '0' && c <= '9'; }))
    return bad_request("Content-Length is not a number");
  const std::string too_large = "request body too large (at most " +
                                std::to_string(limits.max_body_bytes) + " bytes)\n";
  if (length->size() > 18) return Refusal{413, too_large};
  const std::size_t bytes = std::stoull(*length);
  if (bytes > limits.max_body_bytes) return Refusal{413, too_large};
  if (bytes > 0 && !reads_body(head.method)) return bad_request(head.method + " with a body");
  plan.bytes = bytes;
  if (const std::string* expect = head.header("expect")) {
    if (!iequals(*expect, "100-continue")) return Refusal{417, "unknown Expect\n"};
    plan.send_continue = bytes > 0;
  }
  return std::nullopt;
}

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
        response_deadline_(Clock::now() + seconds(limits.response_timeout)) {}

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
  // an event stream's message may wait stall_ to be sent; any other response has its deadline
  Clock::time_point write_deadline() const {
    return c_.event_stream ? Clock::now() + stall_ : response_deadline_;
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
  const Clock::time_point response_deadline_;
  std::uint32_t widest_window_ = 0;  // the peer's advertised window at its widest [bytes]
  std::size_t taken_ = 0;
  bool failed_ = false;
};

// httplib's accept loop calls each task at once, on its own thread: the task only hands the
// connection to the gate (GuardedServer::process_and_close_socket).
class InlineQueue final : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> fn) override { fn(); }
  void shutdown() override {}
};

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
    while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) value.remove_prefix(1);
    while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) value.remove_suffix(1);
    // a header that decides where the request goes or how long it is: once
    static constexpr std::array<std::string_view, 5> kOnce = {
        "host", "origin", "content-length", "transfer-encoding", "content-encoding"};
    if (std::find(kOnce.begin(), kOnce.end(), name) != kOnce.end() && head.header(name))
      return bad_request(name + " twice");
    head.headers.emplace_back(std::move(name), value);
  }
  if (pos != text.size()) return bad_request("bytes after the head");
  return std::nullopt;
}

namespace {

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

  void start() { thread_ = std::thread([this] { run(); }); }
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

}  // namespace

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
    if (c->event_stream) {
      const int size = limits_.stream_send_buffer;
      ::setsockopt(c->fd, SOL_SOCKET, SO_SNDBUF, &size, sizeof size);
    }
    const bool last = c->served + 1 >= limits_.keep_alive_max;
    bool client_closes = false;
    bool ok = false;
    std::size_t taken = 0;
    bool failed = true;
    try {
      ConnectionStream stream(*c, limits_, notice_);
      ok = server_.serve_request(stream, last, client_closes);
      taken = stream.taken();
      failed = stream.failed();
    } catch (...) {
      ok = false;  // the connection closes; the server goes on
    }
    ++c->served;
    const bool whole_request = taken == c->request_size;
    if (ok && whole_request && !failed && !last && !client_closes && !c->event_stream) {
      c->in.erase(0, taken);
      gate_.readmit(std::move(c));
    }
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

namespace {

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
  if (wake_fd_ < 0) throw std::runtime_error("serve: eventfd: " + std::string(std::strerror(errno)));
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
  const auto oldest = std::min_element(connections_.begin(), connections_.end(),
                                       [](const auto& a, const auto& b) {
                                         return a->waiting_since < b->waiting_since;
                                       });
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
  if (std::optional<Refusal> r = parse_request_head(std::string_view(c.in.data(), c.head_size), head))
    return r;
  // Host and Origin first, then the size and form of the body
  if (std::optional<Refusal> r = impl_.admit(head)) return r;
  BodyPlan body;
  if (std::optional<Refusal> r = plan_body(head, limits_, body)) return r;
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

}  // namespace

GuardedServer::GuardedServer(const ServerLimits& limits, std::vector<LaneSpec> lanes,
                             Admission admit, Notice notice) {
  new_task_queue = [] { return new InlineQueue; };
  set_keep_alive_max_count(static_cast<std::size_t>(limits.keep_alive_max));
  set_keep_alive_timeout(static_cast<time_t>(std::ceil(limits.keep_alive_timeout)));
  set_payload_max_length(limits.max_body_bytes);
  impl_ = std::make_unique<Impl>(*this, limits, std::move(lanes), std::move(admit),
                                 std::move(notice));
}

GuardedServer::~GuardedServer() {
  shutdown();
}

void GuardedServer::shutdown() {
  impl_->shutdown();
}

bool GuardedServer::bind_with_backlog(const std::string& host, int port, int backlog) {
  if (!bind_to_port(host, port)) return false;
  // what a client may have sent and the gate not read yet, in the kernel (inherited by every
  // connection; Linux's default grows to tcp_rmem's maximum, 32 MB here)
  const int receive_buffer = static_cast<int>(4 * (impl_->limits().max_head_bytes +
                                                   impl_->limits().max_body_bytes));
  ::setsockopt(svr_sock_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
  // httplib listens with a backlog of 5: a burst of connections would wait for SYN retries
  return ::listen(svr_sock_, backlog) == 0;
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
