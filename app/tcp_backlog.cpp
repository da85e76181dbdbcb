// The kernel's view of a TCP connection (tcp_backlog.hpp). Apart from the server's other sources:
// <linux/tcp.h> (whose tcp_info has tcpi_snd_wnd) cannot be included with <netinet/tcp.h>.
#include "tcp_backlog.hpp"

#include <linux/sockios.h>
#include <linux/tcp.h>
#include <netinet/in.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <cstddef>

namespace pedgait::cli {

std::optional<std::uint32_t> peer_receive_window(int fd) {
  tcp_info info{};
  socklen_t len = sizeof info;
  if (::getsockopt(fd, IPPROTO_TCP, TCP_INFO, &info, &len) != 0) return std::nullopt;
  // kernels before 5.4 fill less of the struct
  if (len < offsetof(tcp_info, tcpi_snd_wnd) + sizeof info.tcpi_snd_wnd) return std::nullopt;
  return info.tcpi_snd_wnd;
}

std::uint32_t queued_bytes(int fd) {
  int queued = 0;
  if (::ioctl(fd, SIOCOUTQ, &queued) != 0 || queued < 0) return 0;
  return static_cast<std::uint32_t>(queued);
}

}  // namespace pedgait::cli
