#include "visual/view/view_server.h"

#include <atomic>
// Before Asio: its C++20 awaitable.hpp uses std::exchange without including <utility>.
#include <utility>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ipc/protocol/handshake.h"
#include "ipc/tcp/address.h"
#include "visual/scene/kinematics.h"
#include "visual/scene/scene_contacts.h"
#include "visual/view/view_assets.h"
#include "visual/view/view_frame.h"

namespace bondsim::visual {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The value of `key` in a target's query ("/ws?token=a%20b" -> "a b"), percent-decoded.
std::optional<std::string> query_value(std::string_view target, std::string_view key) {
  const std::size_t q = target.find('?');
  if (q == std::string_view::npos) return std::nullopt;
  std::string_view rest = target.substr(q + 1);
  while (true) {
    const std::size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    const std::size_t eq = pair.find('=');
    if (pair.substr(0, eq) == key) {
      const std::string_view raw = eq == std::string_view::npos ? std::string_view{} : pair.substr(eq + 1);
      std::string value;
      for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '%' && i + 2 < raw.size()) {
          const int hi = hex_digit(raw[i + 1]), lo = hex_digit(raw[i + 2]);
          if (hi >= 0 && lo >= 0) {
            value += static_cast<char>(hi * 16 + lo);
            i += 2;
            continue;
          }
        }
        value += raw[i] == '+' ? ' ' : raw[i];
      }
      return value;
    }
    if (amp == std::string_view::npos) return std::nullopt;
    rest = rest.substr(amp + 1);
  }
}

std::string_view path_of(std::string_view target) { return target.substr(0, target.find('?')); }

std::string url_encode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
        c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

// ---------------------------------------------------------------------------------
// The state shared between the server thread and its sessions (all on that thread,
// except `live`, which publish() writes under its mutex).

class WsSession;

struct LiveSlot {
  std::mutex mutex;
  std::uint64_t generation = 0;  // bumped by every publish
  std::uint64_t session = 0, states = 0;
  double t = 0.0;
  std::vector<double> q;
  double published_ms = kNaN;
  double session_t0 = 0.0;
  Clock::time_point session_wall0;
  Clock::time_point wall;
};

struct ViewServer::Impl {
  const Scene& scene;
  ViewSetup setup;
  ViewServerOptions options;
  std::optional<Trajectory> trajectory;  // replay
  std::unique_ptr<SceneContacts> contacts;
  std::string description, geometry;     // the scene messages, encoded once

  net::io_context io{1};
  tcp::acceptor acceptor{io};
  net::steady_timer tick{io};
  std::thread thread;
  bool loopback = true;
  std::string host_text;
  std::uint16_t port = 0;

  LiveSlot live;
  std::uint64_t sent_generation = 0;
  std::shared_ptr<const std::string> latest_pose;  // the newest live pose message

  std::vector<std::weak_ptr<WsSession>> sessions;  // server thread only
  std::atomic<std::size_t> open{0};
  std::atomic<std::uint64_t> poses_sent{0};
  bool finishing = false;

  std::mutex done_mutex;
  std::condition_variable done;

  Impl(const Scene& s, const ViewSetup& st, ViewServerOptions o) : scene(s), setup(st), options(std::move(o)) {}

  void say(const std::string& text) const {
    if (options.report) options.report(text);
  }

  // The newest live pose, or the initial pose before any STATE has come.
  std::shared_ptr<const std::string> current_live_pose();
  // Encodes the newest STATE's pose into latest_pose; false if it is there already.
  bool refresh_live_pose();
  std::shared_ptr<const std::string> replay_pose(double t);
  void on_tick();
  void schedule_tick();
  void accept();
  void session_closed();
};

// ---------------------------------------------------------------------------------

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, ViewServer::Impl& server) : ws_(std::move(socket)), server_(server) {}

  void start(http::request<http::empty_body> request) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& r) { r.set(http::field::server, "bondsim-visual"); }));
    ws_.read_message_max(server_.options.max_message_bytes);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  // The newest pose for this browser: replaces one not yet written (latest wins).
  void close_with(websocket::close_reason reason) {
    if (!close_reason_) close_reason_ = std::move(reason);
    write_next();
  }

  void offer(std::shared_ptr<const std::string> pose) {
    if (closed_) return;
    pending_pose_ = std::move(pose);
    write_next();
  }

  void finish() { close_with(websocket::close_reason(websocket::close_code::normal, "run ended")); }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) {
      server_.say("view: refused a WebSocket handshake: " + ec.message());
      return;
    }
    accepted_ = true;
    ++server_.open;
    server_.sessions.push_back(weak_from_this());
    server_.say("view: a browser connected (" + std::to_string(server_.open.load()) + " open)");
    queue_.push_back({std::make_shared<const std::string>(server_.description), false});
    queue_.push_back({std::make_shared<const std::string>(server_.geometry), true});
    if (!server_.trajectory) pending_pose_ = server_.current_live_pose();
    read();
    if (server_.finishing) close_reason_ = websocket::close_reason(websocket::close_code::normal, "run ended");
    write_next();
  }

  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      // A closed tab, a message over the limit (Beast answers it with close 1009), a
      // broken connection: this browser is gone, the others and the run go on.
      if (ec != websocket::error::closed && ec != net::error::operation_aborted)
        server_.say("view: a browser's connection ended: " + ec.message());
      close_done();
      return;
    }
    const std::string text = beast::buffers_to_string(in_.data());
    in_.consume(in_.size());
    const std::optional<double> t = ws_.got_text() ? decode_time_request(text) : std::nullopt;
    if (!t || !server_.trajectory) {
      server_.say("view: a browser sent an unexpected message; closing its connection");
      close_with(websocket::close_reason(websocket::close_code::policy_error, "expected {\"t\": seconds} in replay"));
      return;
    }
    offer(server_.replay_pose(*t));
    read();
  }

  void write_next() {
    if (writing_ || closing_ || closed_ || !accepted_) return;
    std::shared_ptr<const std::string> message;
    bool binary = true;
    bool is_pose = false;
    if (!queue_.empty()) {
      message = queue_.front().bytes;
      binary = queue_.front().binary;
      queue_.pop_front();
    } else if (pending_pose_) {
      message = std::move(pending_pose_);
      pending_pose_.reset();
      is_pose = true;
    } else if (close_reason_) {
      // Beast allows one write at a time, and a close is a write: it waits its turn,
      // after everything queued (the last pose of a finished run).
      closing_ = true;
      ws_.async_close(*close_reason_, [self = shared_from_this()](beast::error_code) { self->close_done(); });
      return;
    } else {
      return;
    }
    writing_ = true;
    ws_.binary(binary);
    ws_.async_write(net::buffer(*message),
                    [self = shared_from_this(), message, is_pose](beast::error_code ec, std::size_t) {
                      self->writing_ = false;
                      if (ec) {
                        self->close_done();
                        return;
                      }
                      if (is_pose) ++self->server_.poses_sent;
                      self->write_next();
                    });
  }

  void close_done() {
    if (closed_) return;
    closed_ = true;
    pending_pose_.reset();
    queue_.clear();
    if (accepted_) server_.session_closed();
  }

  struct Outgoing {
    std::shared_ptr<const std::string> bytes;
    bool binary = true;
  };
  websocket::stream<beast::tcp_stream> ws_;
  ViewServer::Impl& server_;
  beast::flat_buffer in_;
  std::deque<Outgoing> queue_;  // the scene: every message, in order
  std::shared_ptr<const std::string> pending_pose_;
  std::optional<websocket::close_reason> close_reason_;  // to be sent once nothing else is
  bool accepted_ = false, writing_ = false, closing_ = false, closed_ = false;
};

// ---------------------------------------------------------------------------------
// One HTTP connection: files, 404, the token, and the upgrade to a WebSocket at /ws.

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, ViewServer::Impl& server) : stream_(std::move(socket)), server_(server) {}

  void read() {
    parser_.emplace();
    parser_->header_limit(8 * 1024);
    parser_->body_limit(0);  // a viewer's request has no body
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted) {
      beast::error_code ignored;
      stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
      return;
    }
    if (ec) {  // not HTTP, or over the limits: refused, the connection closed
      respond(http::status::bad_request, "bad request: " + ec.message() + "\n", 11, false);
      return;
    }
    http::request<http::empty_body> req = parser_->release();
    const std::string target(req.target());
    const std::string_view path = path_of(target);
    const bool keep = req.keep_alive();
    const unsigned version = req.version();
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      respond(http::status::method_not_allowed, "only GET\n", version, false);
      return;
    }
    const bool private_path = path == "/ws" || path == "/" || path == "/index.html";
    if (private_path && !host_ok(req[http::field::host])) {
      respond(http::status::forbidden, "expected a loopback Host (127.0.0.1, localhost or [::1])\n", version, false);
      return;
    }
    if (private_path && !token_ok(target)) {
      respond(http::status::forbidden, "this viewer needs its token: open the page with ?token=TOKEN\n", version, false);
      return;
    }
    if (path == "/ws") {
      if (!websocket::is_upgrade(req)) {
        respond(http::status::upgrade_required, "expected a WebSocket upgrade at /ws\n", version, false);
        return;
      }
      // A page from another site must not read the scene through a browser on this
      // computer: the Origin, when given, must be this server.
      const std::string origin(req[http::field::origin]);
      if (!origin.empty() && origin != "http://" + std::string(req[http::field::host])) {
        respond(http::status::forbidden, "a WebSocket from another origin\n", version, false);
        return;
      }
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), server_)->start(std::move(req));
      return;
    }
    const std::optional<std::filesystem::path> file = asset_file(server_.options.assets, path);
    if (!file) {
      respond(http::status::not_found, "not found: " + std::string(path) + "\n", version, keep);
      return;
    }
    std::ifstream in(*file, std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    if (!in && !in.eof()) {
      respond(http::status::internal_server_error, "cannot read " + file->filename().string() + "\n", version, false);
      return;
    }
    auto res = std::make_shared<http::response<http::string_body>>(http::status::ok, version);
    res->set(http::field::server, "bondsim-visual");
    res->set(http::field::content_type, content_type(*file));
    res->set(http::field::cache_control, "no-cache");
    res->keep_alive(keep);
    res->body() = req.method() == http::verb::head ? std::string() : body.str();
    res->prepare_payload();
    send(res);
  }

  // Without a token the viewer is on loopback; a Host naming anything else is a page
  // elsewhere that made its own name resolve here (DNS rebinding), not this computer's user.
  bool host_ok(beast::string_view host) const {
    if (!server_.options.token.empty()) return true;
    const std::string h(host);
    const std::size_t colon = h.rfind(':');
    const std::string name = colon != std::string::npos && h.find(']', colon) == std::string::npos ? h.substr(0, colon) : h;
    return name == "127.0.0.1" || name == "localhost" || name == "[::1]";
  }

  bool token_ok(std::string_view target) const {
    if (server_.options.token.empty()) return true;
    const std::optional<std::string> given = query_value(target, "token");
    return given && ipc::tokens_equal(*given, server_.options.token);
  }

  void respond(http::status status, std::string text, unsigned version, bool keep) {
    auto res = std::make_shared<http::response<http::string_body>>(status, version);
    res->set(http::field::server, "bondsim-visual");
    res->set(http::field::content_type, "text/plain; charset=utf-8");
    res->keep_alive(keep);
    res->body() = std::move(text);
    res->prepare_payload();
    send(res);
  }

  void send(std::shared_ptr<http::response<http::string_body>> res) {
    const bool keep = res->keep_alive();
    http::async_write(stream_, *res, [self = shared_from_this(), res, keep](beast::error_code ec, std::size_t) {
      if (ec) return;
      if (!keep) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  beast::tcp_stream stream_;
  ViewServer::Impl& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::empty_body>> parser_;
};

// ---------------------------------------------------------------------------------

std::shared_ptr<const std::string> ViewServer::Impl::current_live_pose() {
  refresh_live_pose();
  if (latest_pose) return latest_pose;
  // Before the first STATE: the scene at its initial pose, at t = 0.
  PoseStamp stamp{0.0, kNaN, 0.0, 0.0, kNaN};
  latest_pose = std::make_shared<const std::string>(
      encode_pose(make_view_frame(scene, contacts.get(), initial_pose(scene)), stamp));
  return latest_pose;
}

bool ViewServer::Impl::refresh_live_pose() {
  PoseStamp stamp;
  Pose pose;
  {
    std::lock_guard lock(live.mutex);
    if (live.generation == sent_generation) return false;
    sent_generation = live.generation;
    pose = Eigen::Map<const Eigen::VectorXd>(live.q.data(), static_cast<Eigen::Index>(live.q.size()));
    const double wall = std::chrono::duration<double>(live.wall - live.session_wall0).count();
    stamp = {live.t, wall > 0.0 ? (live.t - live.session_t0) / wall : kNaN, static_cast<double>(live.states),
             static_cast<double>(live.session), live.published_ms};
  }
  // The kinematics and the contact queries run here, on the server's thread.
  latest_pose = std::make_shared<const std::string>(encode_pose(make_view_frame(scene, contacts.get(), pose), stamp));
  return true;
}

std::shared_ptr<const std::string> ViewServer::Impl::replay_pose(double t) {
  const double clamped = std::clamp(t, setup.t_begin, setup.t_end);
  const std::vector<double> q = trajectory->at(clamped);
  const Pose pose = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
  PoseStamp stamp{clamped, kNaN, 0.0, 0.0, kNaN};
  return std::make_shared<const std::string>(encode_pose(make_view_frame(scene, contacts.get(), pose), stamp));
}

void ViewServer::Impl::on_tick() {
  // Without browsers nothing is computed; one that connects gets the pose then.
  if (sessions.empty() || !refresh_live_pose()) return;
  for (const std::weak_ptr<WsSession>& w : sessions)
    if (const std::shared_ptr<WsSession> s = w.lock()) s->offer(latest_pose);
}

void ViewServer::Impl::schedule_tick() {
  tick.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.max_rate_hz)));
  tick.async_wait([this](beast::error_code ec) {
    if (ec) return;
    on_tick();
    schedule_tick();
  });
}

void ViewServer::Impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) {
      beast::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      std::make_shared<HttpSession>(std::move(socket), *this)->read();
    }
    accept();
  });
}

void ViewServer::Impl::session_closed() {
  std::erase_if(sessions, [](const std::weak_ptr<WsSession>& w) { return w.expired(); });
  {
    std::lock_guard lock(done_mutex);
    --open;
  }
  done.notify_all();
  say("view: a browser left (" + std::to_string(open.load()) + " open)");
}

// ---------------------------------------------------------------------------------

namespace {

std::unique_ptr<ViewServer::Impl> make_impl(const Scene& scene, const ViewSetup& setup, ViewServerOptions options) {
  if (options.token.empty())
    if (const char* t = std::getenv("BONDSIM_TOKEN")) options.token = t;
  if (options.assets.empty()) options.assets = find_view_assets();
  if (!(options.max_rate_hz > 0.0)) throw std::runtime_error("view: the pose rate must be positive");
  auto impl = std::make_unique<ViewServer::Impl>(scene, setup, std::move(options));
  ViewServer::Impl& s = *impl;

  ipc::HostPort where;
  try {
    where = ipc::parse_host_port(s.options.listen, "127.0.0.1", true);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("--view: ") + e.what());
  }
  beast::error_code ec;
  tcp::resolver resolver(s.io);
  const auto results = resolver.resolve(where.host, std::to_string(where.port), tcp::resolver::passive, ec);
  if (ec || results.empty())
    throw std::runtime_error("--view: cannot resolve '" + where.host + "': " + ec.message());
  const tcp::endpoint endpoint = results.begin()->endpoint();
  s.loopback = endpoint.address().is_loopback();
  if (!s.loopback && s.options.token.empty())
    throw std::runtime_error("--view: refusing to serve the viewer on " + where.text() +
                             " (reachable from other computers) without a token, expected --token TEXT or "
                             "$BONDSIM_TOKEN (browsers then open the page with ?token=TEXT)");
  s.acceptor.open(endpoint.protocol(), ec);
  if (!ec) s.acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(endpoint, ec);
  if (!ec) s.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error("--view: cannot listen on " + where.text() + ": " + ec.message());
  s.port = s.acceptor.local_endpoint().port();
  s.host_text = endpoint.address().is_v6() ? "[" + endpoint.address().to_string() + "]" : endpoint.address().to_string();

  if (!scene.contacts.empty()) s.contacts = std::make_unique<SceneContacts>(scene);
  s.description = encode_scene_description(scene, setup);
  s.geometry = encode_scene_geometry(scene, setup.grid);
  return impl;
}

}  // namespace

ViewServer::ViewServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  impl_->accept();
  if (!impl_->trajectory) impl_->schedule_tick();
  impl_->thread = std::thread([this] { impl_->io.run(); });
}

std::unique_ptr<ViewServer> ViewServer::live(const Scene& scene, const ViewSetup& setup, ViewServerOptions options) {
  std::unique_ptr<Impl> impl = make_impl(scene, setup, std::move(options));
  impl->live.q.assign(pose_size(scene), 0.0);
  return std::unique_ptr<ViewServer>(new ViewServer(std::move(impl)));
}

std::unique_ptr<ViewServer> ViewServer::replay(const Scene& scene, const ViewSetup& setup, Trajectory trajectory,
                                               ViewServerOptions options) {
  if (trajectory.times_s.empty()) throw std::runtime_error("view: the trajectory has no rows");
  if (trajectory.joint_count() != pose_size(scene))
    throw std::runtime_error("view: the trajectory has " + std::to_string(trajectory.joint_count()) +
                             " joints, expected the scene's " + std::to_string(pose_size(scene)) +
                             " independent joints");
  std::unique_ptr<Impl> impl = make_impl(scene, setup, std::move(options));
  impl->trajectory = std::move(trajectory);
  return std::unique_ptr<ViewServer>(new ViewServer(std::move(impl)));
}

ViewServer::~ViewServer() {
  net::post(impl_->io, [this] {
    beast::error_code ignored;
    impl_->acceptor.close(ignored);
    impl_->tick.cancel();
  });
  impl_->io.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

void ViewServer::publish(std::uint64_t session, std::uint64_t states, double t, std::span<const double> q) {
  const Clock::time_point now = Clock::now();
  const double ms = wall_ms();
  std::lock_guard lock(impl_->live.mutex);
  LiveSlot& s = impl_->live;
  if (session != s.session) {
    s.session = session;
    s.session_t0 = t;
    s.session_wall0 = now;
  }
  s.states = states;
  s.t = t;
  const std::size_t n = std::min(q.size(), s.q.size());
  std::copy_n(q.begin(), n, s.q.begin());
  s.wall = now;
  s.published_ms = ms;
  ++s.generation;
}

void ViewServer::finish(std::chrono::milliseconds grace) {
  net::post(impl_->io, [this] {
    impl_->finishing = true;
    impl_->tick.cancel();
    if (!impl_->trajectory) impl_->on_tick();  // the last STATE's pose, if not yet sent
    beast::error_code ignored;
    impl_->acceptor.close(ignored);
    for (const std::weak_ptr<WsSession>& w : impl_->sessions)
      if (const std::shared_ptr<WsSession> s = w.lock()) s->finish();
  });
  std::unique_lock lock(impl_->done_mutex);
  // A browser still being greeted counts once its handshake is done; allow for it.
  impl_->done.wait_for(lock, grace, [this] { return impl_->open.load() == 0; });
}

std::uint16_t ViewServer::port() const { return impl_->port; }

std::string ViewServer::url() const {
  std::string u = "http://" + impl_->host_text + ":" + std::to_string(impl_->port) + "/";
  if (!impl_->options.token.empty()) u += "?token=" + url_encode(impl_->options.token);
  return u;
}

std::size_t ViewServer::browsers() const { return impl_->open.load(); }
std::uint64_t ViewServer::poses_sent() const { return impl_->poses_sent.load(); }

}  // namespace bondsim::visual
