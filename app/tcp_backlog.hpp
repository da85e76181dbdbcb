// What a TCP peer has not taken yet of what was sent to it (Linux): the event streams of `pedgait
// serve` drop a viewer that does not read, long before its buffers are full.
#pragma once

#include <cstdint>
#include <optional>

namespace pedgait::cli {

// The receive window the peer advertised last [bytes]: its free buffer space, which shrinks by
// every byte it has received and not read. None when the kernel does not tell.
std::optional<std::uint32_t> peer_receive_window(int fd);

// Bytes in this side's send queue: not yet sent, or sent and not acknowledged.
std::uint32_t queued_bytes(int fd);

}  // namespace pedgait::cli
