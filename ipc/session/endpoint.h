#pragma once
// Where the visualizer is, as a user writes it (`--visual NAME | HOST:PORT`, or the IPC
// component's server field): a bare name is a pipe on this computer, HOST:PORT is TCP.

#include <string>

namespace bondsim::ipc {

struct Endpoint {
  enum class Kind { Pipe, Tcp };
  Kind kind = Kind::Pipe;
  std::string pipe;       // Kind::Pipe: the pipe name
  std::string host_port;  // Kind::Tcp: "HOST:PORT"
  std::string text() const;
};

// Throws Error(Setup) for a bad pipe name or a bad HOST:PORT.
Endpoint parse_endpoint(const std::string& text);

}  // namespace bondsim::ipc
