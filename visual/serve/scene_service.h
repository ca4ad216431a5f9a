#pragma once
// The visualizer's side of a co-simulation, without the transport: what it offers in the
// handshake (one unit per independent joint, its probe names, its contact pairs), the answer to each
// STATE (the probes at those joint values, by the scene's kinematics, and the contact
// points of the pairs the client asked for, contact_answer.h), the frames due (frame_schedule.h,
// rendered by frame_pipeline.h) and what it says when a session ends.  `serve` plugs it
// into an ipc::Server; the answer runs on the server's session thread.
//
// Joint values arrive in the scene's units (rad for revolute joints, mm for prismatic:
// the handshake checked them), so a STATE is a pose as it stands.  With --persist each
// session is a new sequence: the first writes DIR/frame_00000.png ..., session n >= 2
// writes DIR/session_n/frame_00000.png ..., so no session overwrites another's frames.

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "ipc/protocol/handshake.h"
#include "ipc/protocol/messages.h"
#include "ipc/session/server.h"
#include "visual/scene/kinematics.h"
#include "visual/scene/scene.h"
#include "visual/scene/scene_contacts.h"
#include "visual/serve/frame_pipeline.h"
#include "visual/serve/frame_schedule.h"

namespace bondsim::visual {

struct ServeSettings {
  std::filesystem::path frames_dir;  // empty: no frames
  double fps = 25.0;
  FramePipelineSettings pipeline;    // used when frames_dir is set
  std::ostream* progress = nullptr;  // about once a second and at each session's end
  // Called on the session thread after each answer, with the session's number (1, 2, ...)
  // and the STATEs answered in it: what the browser viewer shows (it must not block).
  std::function<void(std::size_t session, std::size_t states, const ipc::State& state)> on_state;
};

class SceneService {
 public:
  // Starts the frame pipeline if frames are asked for (throws if it cannot render) and
  // builds the contact queries if the scene has contact pairs.
  SceneService(const Scene& scene, ServeSettings settings);
  ~SceneService();

  ipc::ServerOffer offer(const std::string& token) const;
  // On the session thread: the PROBE for one STATE; schedules the frames it makes due.
  // Throws (the server then sends ERROR) if a frame cannot be rendered or written, or
  // if the state's time goes back.
  // `pairs`: the contact pairs the session's client asked for (indices into
  // scene.contacts, in its HELLO's order); their points follow the probes.
  ipc::ProbeReply answer(const ipc::State& state, std::span<const std::size_t> pairs = {});
  // After a session: waits for its frames, reports, and returns whether it ended well
  // (BYE and every frame written).  Never throws.
  bool end_session(const ipc::SessionSummary& summary);

  std::size_t sessions() const { return sessions_; }

 private:
  void begin_session();
  std::filesystem::path session_dir() const;
  void report_progress(double t, bool force);

  const Scene& scene_;
  ServeSettings settings_;
  std::unique_ptr<FramePipeline> pipeline_;
  std::unique_ptr<SceneContacts> contacts_;  // null without contact pairs
  std::size_t sessions_ = 0;  // sessions begun
  bool in_session_ = false;
  std::optional<FrameSchedule> schedule_;
  std::size_t frames_before_ = 0;  // pipeline count when the session began
  std::size_t states_ = 0;
  std::set<std::string> warned_joints_;  // "joint N", warned in this session
  Pose pose_;
  std::vector<ScheduledFrame> due_;
  std::chrono::steady_clock::time_point started_, last_report_;
};

}  // namespace bondsim::visual
