# tests/ipc: the protocol (pure), the handshake rules, and both transports with real
# processes (ipc_test_peer is the other process: a fake visualizer or fake dynamics).
add_executable(ipc_protocol_tests
  protocol_roundtrip_test.cpp
  protocol_malformed_test.cpp
  protocol_fuzz_test.cpp
  handshake_test.cpp
)
target_link_libraries(ipc_protocol_tests PRIVATE bondsim_ipc GTest::gtest_main)
bondsim_defaults(ipc_protocol_tests)
gtest_discover_tests(ipc_protocol_tests DISCOVERY_TIMEOUT 60)
