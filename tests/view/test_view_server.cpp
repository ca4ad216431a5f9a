// The viewer's server over real sockets, with a Beast client: files and 404, the
// refusals (method, plain GET at /ws, a bad handshake, an oversized message, the token
// beyond loopback), the scene and the current pose for a browser that connects, poses
// after publish() (latest wins: a browser that never reads holds nothing back), and the
// last pose then a normal close at finish().

#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"
#include "visual/view/view_messages.h"
#include "visual/view/view_server.h"

namespace bv = bondsim::visual;
namespace fs = std::filesystem;
namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

namespace {

struct ViewServerSockets : ::testing::Test {
  void SetUp() override {
    assets = fs::temp_directory_path() / ("bondsim_view_server_" + std::to_string(::getpid()));
    fs::create_directories(assets);
    std::ofstream(assets / "index.html") << "<!DOCTYPE html><title>t</title>";
    std::ofstream(assets / "viewer.js") << "export {};";
    scene = bv::load_scene(fs::path(BONDSIM_SOURCE_DIR) / "scripts/impact_pendulum_v1.scn");
  }
  void TearDown() override { fs::remove_all(assets); }

  bv::ViewServerOptions options(const std::string& listen = "0", const std::string& token = "") const {
    bv::ViewServerOptions o;
    o.listen = listen;
    o.token = token;
    o.assets = assets;
    return o;
  }

  fs::path assets;
  bv::Scene scene;
  net::io_context io;
};

http::response<http::string_body> get(net::io_context& io, std::uint16_t port, const std::string& target,
                                      http::verb verb = http::verb::get, std::string host = "") {
  beast::tcp_stream s(io);
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  http::request<http::empty_body> req(verb, target, 11);
  req.set(http::field::host, host.empty() ? "127.0.0.1:" + std::to_string(port) : host);
  http::write(s, req);
  beast::flat_buffer b;
  http::response<http::string_body> res;
  http::read(s, b, res);
  return res;
}

struct Browser {
  explicit Browser(net::io_context& io, std::uint16_t port, const std::string& target = "/ws") : ws(io) {
    beast::get_lowest_layer(ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    ws.handshake("127.0.0.1:" + std::to_string(port), target);
  }
  std::string next() {
    beast::flat_buffer b;
    ws.read(b);
    return beast::buffers_to_string(b.data());
  }
  // Reads the scene's two messages; returns the first pose.
  std::string greeted() {
    const nlohmann::json d = nlohmann::json::parse(next());
    EXPECT_EQ(d["type"], "scene");
    const std::string g = next();
    std::uint32_t kind = 0;
    std::memcpy(&kind, g.data(), 4);
    EXPECT_EQ(kind, bv::kGeometryMessage);
    return next();
  }
  websocket::stream<beast::tcp_stream> ws;
};

double time_of(const std::string& pose) {
  double t = 0;
  std::memcpy(&t, pose.data() + 24, 8);
  return t;
}

}  // namespace

TEST_F(ViewServerSockets, FilesNotFoundAndRefusals) {
  const auto server = bv::ViewServer::live(scene, {}, options());
  const std::uint16_t port = server->port();
  EXPECT_EQ(get(io, port, "/").result(), http::status::ok);
  EXPECT_EQ(get(io, port, "/").body(), "<!DOCTYPE html><title>t</title>");
  const auto js = get(io, port, "/viewer.js");
  EXPECT_EQ(js.result(), http::status::ok);
  EXPECT_EQ(js[http::field::content_type], "text/javascript; charset=utf-8");
  EXPECT_EQ(get(io, port, "/nothing.js").result(), http::status::not_found);
  EXPECT_EQ(get(io, port, "/../index.html").result(), http::status::not_found);
  EXPECT_EQ(get(io, port, "/", http::verb::post).result(), http::status::method_not_allowed);
  EXPECT_EQ(get(io, port, "/ws").result(), http::status::upgrade_required);
  EXPECT_EQ(get(io, port, "/", http::verb::get, "localhost:" + std::to_string(port)).result(), http::status::ok);
  // A name that resolves here by someone else's doing (DNS rebinding) is refused.
  EXPECT_EQ(get(io, port, "/", http::verb::get, "evil.example:" + std::to_string(port)).result(),
            http::status::forbidden);
  // An upgrade without Sec-WebSocket-Key: Beast refuses the handshake with 400.
  {
    beast::tcp_stream s(io);
    s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    http::request<http::empty_body> req(http::verb::get, "/ws", 11);
    req.set(http::field::host, "127.0.0.1");
    req.set(http::field::connection, "upgrade");
    req.set(http::field::upgrade, "websocket");
    http::write(s, req);
    beast::flat_buffer b;
    http::response<http::string_body> res;
    http::read(s, b, res);
    EXPECT_EQ(res.result(), http::status::bad_request);
  }
  // Garbage instead of HTTP: 400, and the server goes on.
  {
    beast::tcp_stream s(io);
    s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    net::write(s, net::buffer(std::string("\x16\x03\x01 not http\r\n\r\n")));
    beast::flat_buffer b;
    http::response<http::string_body> res;
    http::read(s, b, res);
    EXPECT_EQ(res.result(), http::status::bad_request);
  }
  // A message over the limit closes that browser's socket with 1009; others go on.
  Browser big(io, port), other(io, port);
  big.greeted();
  other.greeted();
  big.ws.text(true);
  big.ws.write(net::buffer(std::string(4096, 'x')));
  beast::flat_buffer b;
  beast::error_code ec;
  big.ws.read(b, ec);
  // The server sends close 1009 and tears the connection down; the client sees the
  // close frame (its reply may meet a closed socket).
  EXPECT_TRUE(ec) << ec.message();
  EXPECT_EQ(big.ws.reason().code, websocket::close_code::too_big) << ec.message();
  const std::vector<double> q{0.3};
  server->publish(1, 1, 0.5, q);
  EXPECT_EQ(time_of(other.next()), 0.5);
  EXPECT_EQ(get(io, port, "/").result(), http::status::ok);
}

TEST_F(ViewServerSockets, TokenBeyondLoopback) {
  EXPECT_THROW(bv::ViewServer::live(scene, {}, options("0.0.0.0:0")), std::runtime_error);
  const auto server = bv::ViewServer::live(scene, {}, options("0.0.0.0:0", "s3cret"));
  const std::uint16_t port = server->port();
  EXPECT_EQ(get(io, port, "/").result(), http::status::forbidden);
  EXPECT_EQ(get(io, port, "/?token=wrong").result(), http::status::forbidden);
  EXPECT_EQ(get(io, port, "/?token=s3cret").result(), http::status::ok);
  EXPECT_EQ(get(io, port, "/ws?token=s3cre").result(), http::status::forbidden);
  EXPECT_NE(server->url().find("?token=s3cret"), std::string::npos);
  Browser b(io, port, "/ws?token=s3cret");
  EXPECT_EQ(time_of(b.greeted()), 0.0);
}

TEST_F(ViewServerSockets, LatestPoseWinsAndAStalledBrowserHoldsNothingBack) {
  const auto server = bv::ViewServer::live(scene, {}, options());
  Browser stalled(io, server->port());  // connects, never reads
  Browser reader(io, server->port());
  EXPECT_EQ(time_of(reader.greeted()), 0.0);  // before any STATE: the initial pose at t = 0
  std::vector<double> q{0.0};
  const int n = 20000;
  for (int k = 1; k <= n; ++k) {
    q[0] = 1e-4 * k;
    server->publish(1, static_cast<std::uint64_t>(k), 1e-3 * k, q);
  }
  // Far fewer messages than STATEs arrive (at most 60 a second), and the last is the last STATE.
  int received = 0;
  double t = 0;
  while (t != 1e-3 * n) {
    t = time_of(reader.next());
    ++received;
  }
  EXPECT_LT(received, n / 10);
  // A browser that comes late gets the scene and the current pose at once.
  Browser late(io, server->port());
  const std::string pose = late.greeted();
  EXPECT_EQ(time_of(pose), 1e-3 * n);
  double q1 = 0;
  std::memcpy(&q1, pose.data() + bv::kPoseHeaderBytes, 8);
  EXPECT_EQ(q1, 1e-4 * n);
  EXPECT_EQ(server->browsers(), 3u);
}

TEST_F(ViewServerSockets, FinishSendsTheLastPoseThenCloses) {
  const auto server = bv::ViewServer::live(scene, {}, options());
  Browser b(io, server->port());
  b.greeted();
  const std::vector<double> q{0.25};
  server->publish(1, 1, 0.75, q);
  // This client reads only after finish() returns, so finish() waits out its grace for
  // the close reply; what it sent is delivered regardless.
  server->finish(std::chrono::milliseconds(100));
  double t = 0;
  beast::error_code ec;
  while (!ec) {
    beast::flat_buffer buf;
    b.ws.read(buf, ec);
    if (!ec) t = time_of(beast::buffers_to_string(buf.data()));
  }
  EXPECT_EQ(t, 0.75);
  EXPECT_EQ(ec, websocket::error::closed);
  EXPECT_EQ(b.ws.reason().code, websocket::close_code::normal);
  EXPECT_EQ(std::string(b.ws.reason().reason.c_str()), "run ended");
}

TEST_F(ViewServerSockets, ReplayAnswersTheTimeAsked) {
  bv::Trajectory tr;
  tr.times_s = {0.0, 1.0};
  tr.values = {{0.0}, {1.0}};
  bv::ViewSetup setup;
  setup.mode = bv::ViewMode::Replay;
  setup.t_end = 1.0;
  const auto server = bv::ViewServer::replay(scene, setup, tr, options());
  Browser b(io, server->port());
  const nlohmann::json d = nlohmann::json::parse(b.next());
  EXPECT_EQ(d["mode"], "replay");
  b.next();  // geometry; replay sends no pose unasked
  b.ws.text(true);
  b.ws.write(net::buffer(std::string(R"({"t": 0.25})")));
  const std::string pose = b.next();
  EXPECT_EQ(time_of(pose), 0.25);
  double q1 = 0;
  std::memcpy(&q1, pose.data() + bv::kPoseHeaderBytes, 8);
  EXPECT_DOUBLE_EQ(q1, 0.25);  // linear between the rows
  b.ws.write(net::buffer(std::string(R"({"t": 7})")));
  EXPECT_EQ(time_of(b.next()), 1.0);  // held at the end
  b.ws.write(net::buffer(std::string("nonsense")));
  beast::flat_buffer buf;
  beast::error_code ec;
  b.ws.read(buf, ec);
  EXPECT_EQ(ec, websocket::error::closed);
  EXPECT_EQ(b.ws.reason().code, websocket::close_code::policy_error);
}

TEST_F(ViewServerSockets, ReplayOfAMimicSceneTakesTheIndependentJoints) {
  // Joint 2 follows joint 1 at twice its angle: the trajectory has one column, the pose
  // message one joint value, and body 2's frame turns by 2 q1 about z on top of body 1's.
  const fs::path script = assets / "mimic.scn";
  std::ofstream(script) << "Robot M\n  Joint 1 revolute z\n  Joint 2 (shift x 100) revolute z follows 1 times 2\n;\n";
  const bv::Scene mimic = bv::load_scene(script);
  bv::Trajectory two;
  two.times_s = {0.0, 1.0};
  two.values = {{0.0, 0.0}, {1.0, 2.0}};
  bv::ViewSetup setup;
  setup.mode = bv::ViewMode::Replay;
  setup.t_end = 1.0;
  EXPECT_THROW(bv::ViewServer::replay(mimic, setup, two, options()), std::runtime_error);
  bv::Trajectory tr;
  tr.times_s = {0.0, 1.0};
  tr.values = {{0.0}, {1.0}};
  const auto server = bv::ViewServer::replay(mimic, setup, tr, options());
  Browser b(io, server->port());
  const nlohmann::json d = nlohmann::json::parse(b.next());
  EXPECT_EQ(d["joints"], 1);
  b.next();  // geometry
  b.ws.text(true);
  b.ws.write(net::buffer(std::string(R"({"t": 0.5})")));
  const std::string pose = b.next();
  std::uint32_t joints = 0;
  std::memcpy(&joints, pose.data() + 12, 4);
  EXPECT_EQ(joints, 1u);
  double q1 = 0;
  std::memcpy(&q1, pose.data() + bv::kPoseHeaderBytes, 8);
  EXPECT_DOUBLE_EQ(q1, 0.5);
  // Body 2's frame (column-major 3x4 floats after the joint value and body 0, 1): its
  // rotation is Rz(3 q1) in the model frame; the viewer frame is the identity here.
  float m[12];
  std::memcpy(m, pose.data() + bv::kPoseHeaderBytes + 8 + 2 * 48, sizeof m);
  EXPECT_NEAR(m[0], std::cos(1.5), 1e-6);
  EXPECT_NEAR(m[1], std::sin(1.5), 1e-6);
  EXPECT_NEAR(m[9], 100 * std::cos(0.5), 1e-4);
  EXPECT_NEAR(m[10], 100 * std::sin(0.5), 1e-4);
}
