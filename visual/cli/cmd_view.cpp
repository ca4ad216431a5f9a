// `bondsim-visual view SCRIPT --trajectory FILE.csv [--view [HOST:]PORT] [--fps N]
//  [--token T] [the render command's camera options]`: replays a finished run in the
// browser (docs/viewer.md).  The page plays, pauses, changes speed and seeks; the server
// answers each time it asks for with the trajectory's pose there.  The default camera
// frames the poses of the frames `render --trajectory` makes at the same --fps, so the
// page at t = k/fps shows frame k.  Runs until SIGINT or SIGTERM (exit 0).
// This file maps the command line onto visual/view.

#include <pthread.h>
#include <signal.h>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "diagnostics/source_error.h"
#include "visual/cli/commands.h"
#include "visual/cli/scene_options.h"
#include "visual/cli/view_options.h"
#include "visual/cli/viewer_setup.h"
#include "visual/render/sequence/frame_sequence.h"
#include "visual/render/sequence/trajectory_csv.h"
#include "visual/scene/kinematics.h"

namespace bondsim::visual::cli {
namespace {

struct ViewCommandOptions {
  SceneOptions scene;
  std::string trajectory;
  std::string listen = "0";
  std::string token;
  double fps = 25.0;
  ViewOptions view;
};

Trajectory load_or_throw(const Scene& scene, const std::string& file) {
  const std::vector<JointType> joint_types = pose_joint_types(scene);
  try {
    return load_trajectory_csv(file, joint_types);
  } catch (const TrajectoryCsvError& e) {
    throw SourceError(SourceLoc{e.file, static_cast<int>(e.line), static_cast<int>(e.column)}, e.message);
  }
}

int view(const ViewCommandOptions& o) {
  const Scene scene = load_scene_or_throw(o.scene);
  Trajectory trajectory = load_or_throw(scene, o.trajectory);
  // The poses of the frames `render --trajectory` would make (at least the first row's).
  const std::size_t count = std::max<std::size_t>(frame_count(std::max(trajectory.end_time(), 0.0), o.fps), 1);
  std::vector<BodyPoses> frames;
  frames.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::vector<double> q = trajectory.at(frame_time(k, o.fps));
    frames.push_back(viewer_body_poses(scene, Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()))));
  }
  const Eigen::AlignedBox3d box = sequence_bounds(scene, frames);
  ViewSetup setup = viewer_setup_from(o.view, ViewMode::Replay, bounding_sphere(box), box);
  setup.t_begin = std::min(0.0, trajectory.times_s.front());
  setup.t_end = trajectory.end_time();

  // SIGINT and SIGTERM are taken by sigwait below: blocked before the server's thread
  // exists, so it inherits the mask and only this thread receives them.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  const std::unique_ptr<ViewServer> server = ViewServer::replay(
      scene, setup, std::move(trajectory), viewer_server_options(o.listen, o.token, "bondsim-visual view"));
  std::cout << "view " << server->url() << std::endl;
  std::cerr << "bondsim-visual view: replaying " << o.trajectory << " (t = " << setup.t_begin << " to " << setup.t_end
            << " s) at " << server->url() << "; Ctrl-C to stop" << std::endl;
  int signal_number = 0;
  sigwait(&stop, &signal_number);
  server->finish(std::chrono::milliseconds(1000));
  std::cerr << "bondsim-visual view: stopped by " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM") << std::endl;
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ViewCommandOptions>();
  CLI::App* sub = app.add_subcommand("view", "replay a finished run's trajectory in a browser");
  add_scene_options(*sub, o->scene);
  sub->add_option("--trajectory", o->trajectory, "CSV of t_s and q1_rad, q2_rad, ... (or _deg, _mm) columns")
      ->type_name("FILE.csv")
      ->required();
  sub->add_option("--view", o->listen,
                  "serve the page on [HOST:]PORT (127.0.0.1 unless HOST is given; default 0: any free port)")
      ->type_name("[HOST:]PORT");
  sub->add_option("--token", o->token,
                  "the token browsers must give as ?token= (default $BONDSIM_TOKEN; required beyond loopback)");
  sub->add_option("--fps", o->fps, "the frame rate whose frames the default camera frames (default 25)")
      ->check(CLI::PositiveNumber);
  add_view_options(*sub, o->view);
  sub->callback([o, &exit_code] { exit_code = view(*o); });
}

}  // namespace bondsim::visual::cli
