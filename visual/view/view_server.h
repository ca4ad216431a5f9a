#pragma once
// The browser viewer's server: HTTP for the page (its scripts and three.js, from the
// asset folder, view_assets.h) and a WebSocket at /ws that sends each browser the scene
// once (view_messages.h) and then poses.  Boost.Beast on Boost.Asio, on a thread of its
// own, so nothing here ever waits for a browser on the caller's thread.
//
// Live (`serve --view`): the co-simulation's session thread calls publish() for every
// STATE; that only copies the joint values into a slot under a short lock.  The server
// thread looks at the slot at most max_rate_hz times a second and sends the newest pose
// to every browser: latest wins, per browser, so a slow, hidden or closed browser holds
// at most one pose message and never slows the run.  A browser that connects mid-run
// gets the scene and the current pose at once.
// Replay (`view --trajectory`): each browser asks for the time it shows ({"t": s}) and
// gets the trajectory's pose at that time.
//
// Loopback by default; beyond loopback the same token rule as the co-simulation's TCP
// endpoint: a token is required, and the page and the WebSocket need ?token=TOKEN.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "visual/render/sequence/trajectory.h"
#include "visual/scene/scene.h"
#include "visual/view/view_messages.h"

namespace bondsim::visual {

struct ViewServerOptions {
  std::string listen = "0";       // [HOST:]PORT: 127.0.0.1 unless HOST is given; 0: a free port
  std::string token;              // empty: $BONDSIM_TOKEN; required beyond loopback
  std::filesystem::path assets;   // the page and three.js (find_view_assets())
  double max_rate_hz = 60.0;      // pose messages per second per browser, at most
  std::size_t max_message_bytes = 1024;  // larger messages from a browser close its socket
  // Connections and refusals, from the server thread.  Default: nothing said.
  std::function<void(const std::string&)> report;
};

class ViewServer {
 public:
  // Listening starts here.  Throws std::runtime_error for a bad or busy address, a
  // non-loopback address without a token, or missing assets.  `scene` must outlive it.
  static std::unique_ptr<ViewServer> live(const Scene& scene, const ViewSetup& setup, ViewServerOptions options);
  static std::unique_ptr<ViewServer> replay(const Scene& scene, const ViewSetup& setup, Trajectory trajectory,
                                            ViewServerOptions options);
  ~ViewServer();  // closes every connection, joins the server thread
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  // Live: the joint values (rad, mm) of STATE number `states` (1, 2, ...) of session
  // `session` at time t.  Any thread; never blocks on a browser.
  void publish(std::uint64_t session, std::uint64_t states, double t, std::span<const double> q);

  // Sends the latest pose to every browser, closes their sockets (status 1000, "run
  // ended") and waits until they have gone, at most `grace`.
  void finish(std::chrono::milliseconds grace);

  std::uint16_t port() const;
  std::string url() const;      // "http://127.0.0.1:8000/" (with ?token=... when one is set)
  std::size_t browsers() const; // WebSockets open now
  std::uint64_t poses_sent() const;  // pose messages written to browsers so far

  struct Impl;

 private:
  explicit ViewServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondsim::visual
