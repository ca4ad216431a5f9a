#pragma once
// Internal: one session of a server on an accepted connection, from HELLO to its end.
// Never throws for anything the client does; the summary says how it ended.

#include <atomic>
#include <functional>

#include "ipc/session/server.h"

namespace bondsim::ipc {

class Connection;

SessionSummary serve_session(Connection& connection, const ServerOptions& options, const Server::ContactHandler& handler,
                             const std::function<void(const std::string&)>& report);

}  // namespace bondsim::ipc
