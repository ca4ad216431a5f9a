#pragma once
// Server side of the pipe transport: claims the name (fifo_claim.h) and accepts one
// client at a time.
//
// Open order, chosen so neither side can block the other: the server holds the c2s read
// end open (non-blocking) while it waits; a client opens s2c for reading first, then c2s
// for writing, then sends HELLO; when c2s becomes readable the server opens s2c for
// writing, which succeeds because the client already reads it.  No open ever blocks.

#include <memory>
#include <string>

#include "ipc/transport/deadline.h"

namespace bondsim::ipc {

class Connection;
class FifoClaim;
class Reactor;

class FifoListener {
 public:
  FifoListener(const std::string& name, const std::string& dir, bool cleanup_on_signal,
               std::shared_ptr<Reactor> reactor);
  ~FifoListener();

  // Waits for a client's first bytes; throws Error(Stopped | Timeout | Setup).
  std::unique_ptr<Connection> accept(Deadline deadline);

  const FifoClaim& claim() const { return *claim_; }
  std::string describe() const;  // "pipe 'robot' (/run/user/1000/bondsim)"

 private:
  std::unique_ptr<FifoClaim> claim_;
  std::shared_ptr<Reactor> reactor_;
};

}  // namespace bondsim::ipc
