#include "ipc/transport/reactor.h"

#include <boost/asio/error.hpp>
#include <cstdio>

namespace bondsim::ipc {

ByteStream::Result result_of(const boost::system::error_code& ec, std::size_t bytes,
                             Reactor::Wait wait) {
  using S = ByteStream::Status;
  // Bytes that arrived just before a timeout or stop are delivered, not lost.
  if (bytes > 0) return {S::Ok, bytes, {}};
  if (!ec) return {S::Ok, bytes, {}};
  if (ec == boost::asio::error::operation_aborted) {
    return {wait == Reactor::Wait::Stopped ? S::Stopped : S::TimedOut, 0, {}};
  }
  if (ec == boost::asio::error::eof || ec == boost::asio::error::broken_pipe ||
      ec == boost::asio::error::connection_reset || ec == boost::asio::error::not_connected) {
    return {S::Eof, 0, ec.message()};
  }
  return {S::Failed, 0, ec.message()};
}

std::string seconds_text(std::chrono::milliseconds d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f s", static_cast<double>(d.count()) / 1000.0);
  return b;
}

}  // namespace bondsim::ipc
