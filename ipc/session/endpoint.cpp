#include "ipc/session/endpoint.h"

#include "ipc/fifo/fifo_dir.h"
#include "ipc/tcp/address.h"

namespace bondsim::ipc {

std::string Endpoint::text() const { return kind == Kind::Pipe ? "pipe '" + pipe + "'" : "TCP " + host_port; }

Endpoint parse_endpoint(const std::string& text) {
  Endpoint e;
  if (text.find(':') != std::string::npos) {
    e.kind = Endpoint::Kind::Tcp;
    e.host_port = parse_host_port(text, "", /*allow_port_zero=*/false).text();
  } else {
    validate_pipe_name(text);
    e.pipe = text;
  }
  return e;
}

}  // namespace bondsim::ipc
