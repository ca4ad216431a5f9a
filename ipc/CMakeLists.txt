# ipc/: the co-simulation protocol (protocol/) beside its two transports
# (fifo/: POSIX named pipes, tcp/: TCP), both on Boost.Asio.
#   protocol/  messages <-> bytes, handshake rules (pure, no I/O)
#   transport/ byte streams with deadlines on Boost.Asio, framing into messages
#   fifo/      the FIFO pair: private directory, stale detection, open order
#   tcp/       listen/connect, TCP_NODELAY, addresses, tokens
#   session/   Server (visualizer side) and Client (dynamics side)
# The protocol alone (frames, codec, handshake rules): no transport, no Boost; what the
# decoder's fuzz harness links (fuzz/).
add_library(bondsim_ipc_protocol
  protocol/messages.cpp
  protocol/wire.cpp
  protocol/encode.cpp
  protocol/decode.cpp
  protocol/handshake.cpp
)
target_include_directories(bondsim_ipc_protocol PUBLIC ${PROJECT_SOURCE_DIR})
bondsim_defaults(bondsim_ipc_protocol)

add_library(bondsim_ipc
  transport/reactor.cpp
  transport/readiness.cpp
  transport/connection.cpp
  fifo/fifo_dir.cpp
  fifo/signals.cpp
  fifo/fifo_claim.cpp
  fifo/fifo_stream.cpp
  fifo/fifo_listener.cpp
  fifo/fifo_connect.cpp
  tcp/address.cpp
  tcp/tcp_stream.cpp
  tcp/tcp_listener.cpp
  tcp/tcp_connect.cpp
  session/endpoint.cpp
  session/server_session.cpp
  session/server.cpp
  session/client.cpp
)
target_include_directories(bondsim_ipc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_ipc PUBLIC bondsim_ipc_protocol Boost::headers Threads::Threads)
bondsim_defaults(bondsim_ipc)
