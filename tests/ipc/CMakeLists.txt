# tests/ipc: the protocol (pure), the handshake rules, and both transports with real
# processes (ipc_test_peer is the other process: a fake visualizer or fake dynamics).
add_executable(ipc_protocol_tests
  protocol_roundtrip_test.cpp
  protocol_malformed_test.cpp
  protocol_fuzz_test.cpp
  protocol_golden_test.cpp
  protocol_contacts_test.cpp
  handshake_test.cpp
  address_test.cpp
)
target_link_libraries(ipc_protocol_tests PRIVATE bondsim_ipc GTest::gtest_main)
bondsim_defaults(ipc_protocol_tests)
gtest_discover_tests(ipc_protocol_tests DISCOVERY_TIMEOUT 60)

add_executable(ipc_test_peer test_peer.cpp)
target_link_libraries(ipc_test_peer PRIVATE bondsim_ipc CLI11::CLI11)
bondsim_defaults(ipc_test_peer)

add_executable(ipc_transport_tests
  peer_process.cpp
  session_test.cpp
  fault_test.cpp
  fifo_setup_test.cpp
  tcp_token_test.cpp
  contact_session_test.cpp
  protocol_promises_test.cpp
)
target_link_libraries(ipc_transport_tests PRIVATE bondsim_ipc GTest::gtest_main)
target_compile_definitions(ipc_transport_tests PRIVATE IPC_TEST_PEER_PATH="$<TARGET_FILE:ipc_test_peer>")
add_dependencies(ipc_transport_tests ipc_test_peer)
bondsim_defaults(ipc_transport_tests)
gtest_discover_tests(ipc_transport_tests DISCOVERY_TIMEOUT 60)
