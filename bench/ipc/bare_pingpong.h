#pragma once
// The baseline: the same ping-pong as a lock-step exchange (an 80-byte request, the size
// of a STATE frame with 6 joint values, and a 56-byte reply, the size of a PROBE frame
// with one probe's x y z) between two plain processes with read()/write(), no framing,
// no event loop.  Our exchange is measured against it on the same transport.

#include <cstdint>
#include <string>
#include <vector>

namespace bondsim::ipc::bench {

inline constexpr std::size_t kRequestBytes = 80;  // 28 header + 4 count + 6 x 8
inline constexpr std::size_t kReplyBytes = 56;    // 28 header + 4 count + 1 x 24

// How a side waits for its peer's bytes.  Blocking: read() blocks (the baseline).
// Ppoll: ppoll() first, as any implementation that can time out or be stopped must
// (the client with a 5 s timeout, the server also watching an eventfd), then read():
// the floor for bondsim_ipc, which waits exactly so.
enum class Wait { Blocking, Ppoll };

// Server ends: answer every request until end of stream.
void bare_fifo_server(const std::string& c2s, const std::string& s2c, Wait wait);
// Prints "ready PORT" on stdout once listening on 127.0.0.1.  With `split_reply`, the
// reply leaves in two writes (header, then payload), and TCP_NODELAY is off on both ends:
// the paper's complaint about TCP.
void bare_tcp_server(bool no_delay, bool split_reply, Wait wait);

// Client ends: `n` round trips, each timed, in ns.
std::vector<std::int64_t> bare_fifo_client(const std::string& c2s, const std::string& s2c, std::size_t n, Wait wait);
std::vector<std::int64_t> bare_tcp_client(std::uint16_t port, bool no_delay, std::size_t n, Wait wait);

}  // namespace bondsim::ipc::bench
