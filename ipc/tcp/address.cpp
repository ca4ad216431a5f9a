#include "ipc/tcp/address.h"

#include <charconv>

#include "ipc/protocol/error.h"

namespace bondsim::ipc {

namespace {
[[noreturn]] void bad(std::string_view text, const std::string& found, const std::string& expected) {
  throw Error(Error::Kind::Setup,
              "'" + std::string(text) + "': error: " + found + ", expected " + expected);
}
}  // namespace

std::string HostPort::text() const {
  const bool v6 = host.find(':') != std::string::npos;
  return (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

HostPort parse_host_port(std::string_view text, std::string_view default_host, bool allow_port_zero) {
  HostPort hp;
  std::string_view port_text;
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find(']');
    if (close == std::string_view::npos) bad(text, "'[' without ']'", "[IPV6-ADDRESS]:PORT");
    hp.host = std::string(text.substr(1, close - 1));
    if (close + 1 >= text.size() || text[close + 1] != ':') bad(text, "no ':PORT' after ']'", "[IPV6-ADDRESS]:PORT");
    port_text = text.substr(close + 2);
  } else {
    const auto colon = text.rfind(':');
    if (colon == std::string_view::npos) {
      if (default_host.empty()) bad(text, "no ':'", "HOST:PORT");
      hp.host = std::string(default_host);
      port_text = text;
    } else {
      hp.host = std::string(text.substr(0, colon));
      if (hp.host.find(':') != std::string::npos) bad(text, "an IPv6 address without brackets", "[IPV6-ADDRESS]:PORT");
      port_text = text.substr(colon + 1);
    }
  }
  if (hp.host.empty()) bad(text, "an empty host", "a host name or address before ':'");
  unsigned port = 0;
  const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port_text.empty() || ec != std::errc() || end != port_text.data() + port_text.size()) {
    bad(text, "port '" + std::string(port_text) + "'", "a number from 1 to 65535");
  }
  if (port > 65535 || (port == 0 && !allow_port_zero)) {
    bad(text, "port " + std::to_string(port), allow_port_zero ? "0 to 65535" : "1 to 65535");
  }
  hp.port = static_cast<std::uint16_t>(port);
  return hp;
}

}  // namespace bondsim::ipc
