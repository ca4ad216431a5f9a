#pragma once
// TCP endpoint text: "HOST:PORT", "[IPV6]:PORT", and for listening also a bare "PORT".
// Pure parsing; resolution happens in tcp_listener / tcp_connect.

#include <cstdint>
#include <string>
#include <string_view>

namespace bondsim::ipc {

struct HostPort {
  std::string host;  // without brackets
  std::uint16_t port = 0;
  std::string text() const;  // "host:port" or "[v6]:port"
};

// Throws Error(Setup) "'TEXT': error: <found>, expected <what>".  With `default_host`
// non-empty a bare port is accepted and gets that host.  Port 0 is accepted only for
// listening (the system picks one); pass allow_port_zero accordingly.
HostPort parse_host_port(std::string_view text, std::string_view default_host, bool allow_port_zero);

}  // namespace bondsim::ipc
