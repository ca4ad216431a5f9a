#pragma once
// Client side of the TCP transport: resolves HOST:PORT and connects, retrying while the
// server refuses (it may still be starting) until the deadline; TCP_NODELAY is set.

#include <memory>
#include <string>

#include "ipc/transport/deadline.h"

namespace bondsim::ipc {

class Connection;
class Reactor;

// Throws Error(ConnectFailed) with the last reason, or Error(Setup) for bad text.
std::unique_ptr<Connection> tcp_connect(const std::string& host_port, Deadline deadline,
                                        std::shared_ptr<Reactor> reactor);

}  // namespace bondsim::ipc
