// Endpoint text: pipe names and HOST:PORT, with the errors a user sees for bad input.
#include <gtest/gtest.h>

#include "ipc/fifo/fifo_dir.h"
#include "ipc/protocol/error.h"
#include "ipc/session/endpoint.h"
#include "ipc/tcp/address.h"

namespace bondsim::ipc {
namespace {

std::string setup_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Setup);
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

TEST(Address, HostPortForms) {
  auto hp = parse_host_port("visual-pc:5000", "", false);
  EXPECT_EQ(hp.host, "visual-pc");
  EXPECT_EQ(hp.port, 5000);
  hp = parse_host_port("[::1]:6000", "", false);
  EXPECT_EQ(hp.host, "::1");
  EXPECT_EQ(hp.text(), "[::1]:6000");
  hp = parse_host_port("7000", "127.0.0.1", false);
  EXPECT_EQ(hp.text(), "127.0.0.1:7000");
  EXPECT_EQ(parse_host_port("0", "127.0.0.1", true).port, 0);
}

TEST(Address, BadHostPort) {
  EXPECT_EQ(setup_error([] { parse_host_port("host:http", "", false); }),
            "'host:http': error: port 'http', expected a number from 1 to 65535");
  EXPECT_EQ(setup_error([] { parse_host_port("host:70000", "", false); }),
            "'host:70000': error: port 70000, expected 1 to 65535");
  EXPECT_EQ(setup_error([] { parse_host_port("host:0", "", false); }), "'host:0': error: port 0, expected 1 to 65535");
  EXPECT_EQ(setup_error([] { parse_host_port(":80", "", false); }),
            "':80': error: an empty host, expected a host name or address before ':'");
  EXPECT_EQ(setup_error([] { parse_host_port("::1:80", "", false); }),
            "'::1:80': error: an IPv6 address without brackets, expected [IPV6-ADDRESS]:PORT");
  EXPECT_EQ(setup_error([] { parse_host_port("[::1]80", "", false); }),
            "'[::1]80': error: no ':PORT' after ']', expected [IPV6-ADDRESS]:PORT");
  EXPECT_EQ(setup_error([] { parse_host_port("5000", "", false); }), "'5000': error: no ':', expected HOST:PORT");
}

TEST(Address, EndpointKinds) {
  const Endpoint pipe = parse_endpoint("abb_irb1600");
  EXPECT_EQ(pipe.kind, Endpoint::Kind::Pipe);
  EXPECT_EQ(pipe.text(), "pipe 'abb_irb1600'");
  const Endpoint tcp = parse_endpoint("10.0.0.7:5000");
  EXPECT_EQ(tcp.kind, Endpoint::Kind::Tcp);
  EXPECT_EQ(tcp.host_port, "10.0.0.7:5000");
}

TEST(Address, BadPipeNames) {
  EXPECT_EQ(setup_error([] { parse_endpoint("a/b"); }),
            "pipe name 'a/b' contains '/', expected only letters, digits, '.', '_' or '-'");
  EXPECT_EQ(setup_error([] { parse_endpoint(".hidden"); }), "pipe name '.hidden' starts with '.', expected a letter or digit");
  EXPECT_NE(setup_error([] { parse_endpoint(""); }).find("has 0 characters, expected 1 to 64"), std::string::npos);
  EXPECT_NE(setup_error([] { validate_pipe_name(std::string(65, 'x')); }).find("has 65 characters"), std::string::npos);
}

TEST(Address, DefaultFifoDirFollowsXdgRuntimeDir) {
  const char* old = std::getenv("XDG_RUNTIME_DIR");
  const std::string saved = old ? old : "";
  ::setenv("XDG_RUNTIME_DIR", "/tmp", 1);
  EXPECT_EQ(default_fifo_dir(), "/tmp/bondsim");
  ::unsetenv("XDG_RUNTIME_DIR");
  EXPECT_EQ(default_fifo_dir().rfind("/bondsim-" + std::to_string(::geteuid())),
            default_fifo_dir().size() - std::string("/bondsim-" + std::to_string(::geteuid())).size());
  if (old) ::setenv("XDG_RUNTIME_DIR", saved.c_str(), 1);
}

// docs/protocol.md 1.1 and docs/cosimulation.md: without $XDG_RUNTIME_DIR the directory
// is ${TMPDIR:-/tmp}/bondsim-UID.
TEST(Address, DefaultFifoDirHonoursTmpdir) {
  const char* old_xdg = std::getenv("XDG_RUNTIME_DIR");
  const char* old_tmp = std::getenv("TMPDIR");
  const std::string saved_xdg = old_xdg ? old_xdg : "", saved_tmp = old_tmp ? old_tmp : "";
  ::unsetenv("XDG_RUNTIME_DIR");
  ::setenv("TMPDIR", "/var/tmp", 1);
  EXPECT_EQ(default_fifo_dir(), "/var/tmp/bondsim-" + std::to_string(::geteuid()));
  ::unsetenv("TMPDIR");
  EXPECT_EQ(default_fifo_dir(), "/tmp/bondsim-" + std::to_string(::geteuid()));
  if (old_xdg) ::setenv("XDG_RUNTIME_DIR", saved_xdg.c_str(), 1);
  if (old_tmp) ::setenv("TMPDIR", saved_tmp.c_str(), 1);
}

}  // namespace
}  // namespace bondsim::ipc
