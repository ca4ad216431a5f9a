// `bondsim-visual serve SCRIPT --pipe NAME | --listen [HOST:]PORT [--frames DIR --fps N]
//  [--persist] [--token T] [--view [HOST:]PORT] [--size WxH and the render command's
//  camera options]`:
// the visualizer's side of a co-simulation (docs/cosimulation.md).  It offers the
// script's joints and probes in the handshake, answers every STATE with the probes at
// those joint values, renders a frame every 1/fps of simulated time, and ends with the
// session: 0 after BYE, 1 when the dynamics was lost or the session failed (the frames
// written so far stay).  With --persist it waits for the next client instead.  SIGINT,
// SIGTERM and SIGHUP stop it as the protocol says: BYE to the client being served.
// This file maps the command line onto visual/serve and ipc/session.

#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "ipc/protocol/error.h"
#include "ipc/session/server.h"
#include "visual/cli/commands.h"
#include "visual/cli/scene_options.h"
#include "visual/cli/stop_signals.h"
#include "visual/cli/view_options.h"
#include "visual/cli/viewer_setup.h"
#include "visual/render/scene_bounds.h"
#include "visual/serve/scene_service.h"
#include "visual/serve/workspace_bounds.h"

namespace bondsim::visual::cli {
namespace {

struct ServeCommandOptions {
  SceneOptions scene;
  std::string pipe;
  std::string listen;
  std::string token;
  std::string frames;
  double fps = 25.0;
  bool persist = false;
  double idle_timeout = 0.0;
  std::string view_listen;  // --view [HOST:]PORT; empty: no browser viewer
  double view_rate = ViewServerOptions{}.max_rate_hz;
  ViewOptions view;
};

// One camera for the whole run, chosen before any state arrives: around the reachable
// workspace (workspace_bounds.h), unless --distance / --target say otherwise.
FramePipelineSettings pipeline_settings(const Scene& scene, const ServeCommandOptions& o) {
  FramePipelineSettings p;
  p.render = render_options_from(o.view);
  p.writer = writer_options_from(o.view);
  const WorkspaceBounds reach = reachable_workspace(scene);
  for (const std::string& w : reach.warnings) std::cerr << scene.source_file << ": warning: " << w << '\n';
  if (p.render.show_floor_grid)
    p.render.floor_grid = floor_grid_below(SceneBounds(scene).at(viewer_body_poses(scene, initial_pose(scene))));
  p.camera = frame_camera(reach.sphere, camera_options_from(o.view),
                          static_cast<double>(p.render.width) / p.render.height);
  return p;
}

int serve(const ServeCommandOptions& o) {
  // First, before any thread exists (stop_signals.h); a signal may come before the server.
  std::mutex server_mutex;
  ipc::Server* running = nullptr;
  const StopOnSignals signals([&](int sig) {
    std::cerr << "bondsim-visual serve: " << signal_name(sig) << ": stopping (BYE to a client being served)"
              << std::endl;
    std::lock_guard lock(server_mutex);
    if (running) running->stop();
  });
  apply_gl_threads(o.view);
  const Scene scene = load_scene_or_throw(o.scene);
  ServeSettings settings;
  settings.progress = &std::cerr;
  if (!o.frames.empty()) {
    settings.frames_dir = o.frames;
    settings.fps = o.fps;
    settings.pipeline = pipeline_settings(scene, o);
  }
  std::unique_ptr<ViewServer> viewer;
  if (!o.view_listen.empty()) {
    // The page's default camera is the frames': around the reachable workspace, the grid
    // under the initial pose.
    const Eigen::AlignedBox3d initial = SceneBounds(scene).at(viewer_body_poses(scene, initial_pose(scene)));
    ViewServerOptions vo = viewer_server_options(o.view_listen, o.token, "bondsim-visual serve");
    vo.max_rate_hz = o.view_rate;
    viewer = ViewServer::live(scene, viewer_setup_from(o.view, ViewMode::Live, reachable_workspace(scene).sphere, initial),
                              std::move(vo));
    settings.on_state = [v = viewer.get()](std::size_t session, std::size_t states, const ipc::State& s) {
      v->publish(session, states, s.t, s.values);
    };
  }
  SceneService service(scene, settings);

  ipc::ServerOptions server_options;
  // The token guards TCP clients; over the pipes (this computer's user only) it is the
  // browser viewer's alone.
  server_options.offer = service.offer(o.pipe.empty() ? o.token : std::string());
  server_options.persist = o.persist;
  if (o.idle_timeout > 0.0)
    server_options.idle_timeout = std::chrono::milliseconds(static_cast<long long>(o.idle_timeout * 1000.0));
  server_options.report = [](const std::string& text) { std::cerr << "bondsim-visual serve: " << text << std::endl; };
  bool last_ok = false;
  server_options.on_session_end = [&](const ipc::SessionSummary& s) { last_ok = service.end_session(s); };
  std::unique_ptr<ipc::Server> server = o.pipe.empty() ? ipc::Server::on_tcp(o.listen, std::move(server_options))
                                                       : ipc::Server::on_pipe(o.pipe, std::move(server_options));
  server->start([&](const ipc::State& s, std::span<const std::size_t> pairs) { return service.answer(s, pairs); });
  // Registered for the signal thread while it lives; unregistered before it is destroyed.
  struct Registration {
    std::mutex& mutex;
    ipc::Server*& slot;
    ~Registration() {
      std::lock_guard lock(mutex);
      slot = nullptr;
    }
  } registration{server_mutex, running};
  {
    std::lock_guard lock(server_mutex);
    running = server.get();
    if (signals.received() != 0) server->stop();
  }
  // A machine-readable line for scripts and tests: the server accepts clients from now on.
  std::cout << "ready " << (o.pipe.empty() ? "tcp " + std::to_string(server->port()) : "pipe " + o.pipe)
            << std::endl;
  if (viewer) std::cout << "view " << viewer->url() << std::endl;
  const ipc::SessionSummary end = server->wait();
  // The browsers get the last pose and a close saying the run ended; a browser that
  // does not take them within the grace period is left behind.
  if (viewer) viewer->finish(std::chrono::milliseconds(1000));
  if (end.end == ipc::SessionEnd::Stopped && service.sessions() == 0) {
    std::cerr << "bondsim-visual serve: " << end.message << '\n';
    return 1;
  }
  if (!last_ok) {
    if (end.ok())
      std::cerr << "bondsim-visual serve: error: not every frame was written (see above)\n";
    else
      std::cerr << "bondsim-visual serve: error: the session ended without the client's BYE ("
                << ipc::end_name(end.end) << "), see above\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_serve_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ServeCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "serve", "serve a co-simulation: answer the dynamics' joint values with probe points, render frames");
  add_scene_options(*sub, o->scene);
  CLI::Option* pipe = sub->add_option("--pipe", o->pipe, "serve on the named pipe NAME (this computer)")
                          ->type_name("NAME");
  CLI::Option* listen =
      sub->add_option("--listen", o->listen,
                      "serve on TCP [HOST:]PORT (127.0.0.1 unless HOST is given; port 0: any free port)")
          ->type_name("[HOST:]PORT");
  CLI::Option* token = sub->add_option(
      "--token", o->token,
      "TCP and --view: the shared token a client or browser must give (default $BONDSIM_TOKEN; required beyond "
      "loopback)");
  CLI::Option* view_listen =
      sub->add_option("--view", o->view_listen,
                      "also serve the browser viewer on [HOST:]PORT (127.0.0.1 unless HOST is given; 0: any free port)")
          ->type_name("[HOST:]PORT");
  sub->add_option("--view-rate", o->view_rate, "with --view: pose updates per second per browser, at most (default 60)")
      ->check(CLI::Range(0.1, 1000.0))
      ->needs(view_listen);
  CLI::Option* frames =
      sub->add_option("--frames", o->frames, "write frame_00000.png, ... here (created if missing)")->type_name("DIR");
  sub->add_option("--fps", o->fps, "frames per second of simulated time (default 25)")
      ->check(CLI::PositiveNumber)
      ->needs(frames);
  sub->add_flag("--persist", o->persist, "after a session, wait for the next client instead of exiting");
  sub->add_option("--idle-timeout", o->idle_timeout,
                  "give a session up after this many seconds without a STATE (default: wait; a dead "
                  "client is noticed anyway)")
      ->check(CLI::PositiveNumber);
  const ViewOptionHandles view = add_view_options(*sub, o->view);
  view.encoder_threads->needs(frames);
  pipe->excludes(listen);
  sub->callback([o, pipe, listen, token, view_listen, &exit_code] {
    if (!*pipe && !*listen)
      throw std::runtime_error("serve: no endpoint, expected --pipe NAME or --listen [HOST:]PORT");
    if (*token && !*listen && !*view_listen)
      throw std::runtime_error("serve: --token is for --listen or --view, expected one of them");
    exit_code = serve(*o);
  });
}

}  // namespace bondsim::visual::cli
