#include "bare_pingpong.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace bondsim::ipc::bench {

namespace {

void die(const char* what) {
  std::perror(what);
  throw std::runtime_error(what);
}

// What Wait::Ppoll waits on besides the data: nothing (client, with a timeout) or an
// eventfd nobody writes (server, like bondsim_ipc's stop request).
struct Waiter {
  Wait wait = Wait::Blocking;
  int stop_fd = -1;

  void before_read(int fd) const {
    if (wait == Wait::Blocking) return;
    pollfd f[2] = {{fd, POLLIN, 0}, {stop_fd, POLLIN, 0}};
    if (stop_fd >= 0) {
      ::ppoll(f, 2, nullptr, nullptr);
    } else {
      timespec ts{5, 0};
      ::ppoll(f, 1, &ts, nullptr);
    }
  }
};

// false at end of stream
bool read_exactly(int fd, unsigned char* p, std::size_t n, const Waiter& w) {
  while (n > 0) {
    w.before_read(fd);
    const ssize_t k = ::read(fd, p, n);
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

void write_all(int fd, const unsigned char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k <= 0) die("write");
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

void set_no_delay(int fd, bool on) {
  const int v = on ? 1 : 0;
  if (::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &v, sizeof v) != 0) die("setsockopt");
}

void serve(int in, int out, bool split_reply, Wait wait) {
  unsigned char req[kRequestBytes];
  unsigned char rep[kReplyBytes] = {};
  const Waiter w{wait, wait == Wait::Ppoll ? ::eventfd(0, 0) : -1};
  while (read_exactly(in, req, sizeof req, w)) {
    rep[0] = req[0];  // the reply depends on the request, as a real one does
    if (split_reply) {
      write_all(out, rep, 28);
      write_all(out, rep + 28, sizeof rep - 28);
    } else {
      write_all(out, rep, sizeof rep);
    }
  }
}

std::vector<std::int64_t> ping(int in, int out, std::size_t n, Wait wait) {
  const Waiter w{wait, -1};
  std::vector<std::int64_t> ns;
  ns.reserve(n);
  unsigned char req[kRequestBytes] = {};
  unsigned char rep[kReplyBytes];
  for (std::size_t i = 0; i < n; ++i) {
    req[0] = static_cast<unsigned char>(i);
    const auto t0 = std::chrono::steady_clock::now();
    write_all(out, req, sizeof req);
    if (!read_exactly(in, rep, sizeof rep, w)) die("server closed");
    const auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
  }
  return ns;
}

}  // namespace

void bare_fifo_server(const std::string& c2s, const std::string& s2c, Wait wait) {
  // Blocking opens, in the same order as the client's, so they pair up without deadlock.
  const int in = ::open(c2s.c_str(), O_RDONLY);
  const int out = ::open(s2c.c_str(), O_WRONLY);
  if (in < 0 || out < 0) die("open fifo");
  std::printf("ready 0\n");
  std::fflush(stdout);
  serve(in, out, false, wait);
  ::close(in);
  ::close(out);
}

std::vector<std::int64_t> bare_fifo_client(const std::string& c2s, const std::string& s2c, std::size_t n, Wait wait) {
  const int out = ::open(c2s.c_str(), O_WRONLY);
  const int in = ::open(s2c.c_str(), O_RDONLY);
  if (in < 0 || out < 0) die("open fifo");
  auto ns = ping(in, out, n, wait);
  ::close(out);
  ::close(in);
  return ns;
}

void bare_tcp_server(bool no_delay, bool split_reply, Wait wait) {
  const int l = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  if (::bind(l, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(l, 1) != 0) die("bind/listen");
  socklen_t len = sizeof a;
  ::getsockname(l, reinterpret_cast<sockaddr*>(&a), &len);
  std::printf("ready %u\n", static_cast<unsigned>(ntohs(a.sin_port)));
  std::fflush(stdout);
  const int c = ::accept(l, nullptr, nullptr);
  if (c < 0) die("accept");
  set_no_delay(c, no_delay);
  serve(c, c, split_reply, wait);
  ::close(c);
  ::close(l);
}

std::vector<std::int64_t> bare_tcp_client(std::uint16_t port, bool no_delay, std::size_t n, Wait wait) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) die("connect");
  set_no_delay(s, no_delay);
  auto ns = ping(s, s, n, wait);
  ::close(s);
  return ns;
}

}  // namespace bondsim::ipc::bench
