#pragma once
// Client side of the pipe transport: finds the server's FIFO pair by name and opens it
// in the order fifo_listener.h describes, retrying until the deadline while no server
// is there yet (a visualizer started a moment ago may still be loading its scene).

#include <memory>
#include <string>

#include "ipc/transport/deadline.h"

namespace bondsim::ipc {

class Connection;
class Reactor;

// Throws Error(ConnectFailed) when no server appears before the deadline, Error(Setup)
// for a pipe directory or FIFO that is not private to us, or another client holding the
// name.  `dir` empty means default_fifo_dir().
std::unique_ptr<Connection> fifo_connect(const std::string& name, const std::string& dir, Deadline deadline,
                                         std::shared_ptr<Reactor> reactor);

}  // namespace bondsim::ipc
