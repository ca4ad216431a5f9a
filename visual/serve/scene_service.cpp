#include "visual/serve/scene_service.h"

#include <cstdio>
#include <exception>
#include <ostream>
#include <stdexcept>

#include "visual/render/sequence/frame_sequence.h"
#include "visual/serve/contact_answer.h"

namespace bondsim::visual {

namespace {

using Clock = std::chrono::steady_clock;

std::string joint_unit(const Joint& j) { return j.type == JointType::Revolute ? "rad" : "mm"; }

}  // namespace

SceneService::SceneService(const Scene& scene, ServeSettings settings)
    : scene_(scene), settings_(std::move(settings)) {
  if (!settings_.frames_dir.empty()) {
    FrameSchedule check(settings_.fps);  // rejects a bad rate before anything starts
    (void)check;
    pipeline_ = std::make_unique<FramePipeline>(scene_, settings_.pipeline);
  }
  if (!scene_.contacts.empty()) contacts_ = std::make_unique<SceneContacts>(scene_);
  pose_ = Pose::Zero(static_cast<Eigen::Index>(pose_size(scene_)));
}

SceneService::~SceneService() = default;

ipc::ServerOffer SceneService::offer(const std::string& token) const {
  ipc::ServerOffer o;
  for (const std::size_t k : pose_joints(scene_)) o.joint_units.push_back(joint_unit(scene_.joints[k]));
  for (const Probe& p : scene_.probes) o.probes.push_back(p.name);
  for (const ContactPair& c : scene_.contacts) o.contacts.push_back(c.name);
  o.token = token;
  o.software = "bondsim-visual (" + std::filesystem::path(scene_.source_file).filename().string() + ", " +
               scene_.system_name + ")";
  return o;
}

std::filesystem::path SceneService::session_dir() const {
  if (sessions_ <= 1) return settings_.frames_dir;
  char name[32];
  std::snprintf(name, sizeof name, "session_%zu", sessions_);
  return settings_.frames_dir / name;
}

void SceneService::begin_session() {
  ++sessions_;
  in_session_ = true;
  states_ = 0;
  warned_joints_.clear();
  started_ = last_report_ = Clock::now();
  if (pipeline_) {
    schedule_.emplace(settings_.fps);
    frames_before_ = pipeline_->frames_written();
    std::filesystem::create_directories(session_dir());
  }
}

ipc::ProbeReply SceneService::answer(const ipc::State& state, std::span<const std::size_t> pairs) {
  if (!in_session_) begin_session();
  for (std::size_t j = 0; j < state.values.size(); ++j) pose_[static_cast<Eigen::Index>(j)] = state.values[j];
  const std::vector<Eigen::Isometry3d> frames = body_frames(scene_, pose_);
  ipc::ProbeReply reply{state.seq, state.t, {}};
  reply.points.reserve(scene_.probes.size());
  for (const Probe& p : scene_.probes) {
    const Eigen::Vector3d x = probe_coordinates(frames, p);
    reply.points.push_back({x.x(), x.y(), x.z()});
  }
  if (!pairs.empty()) {
    // The handshake grants only the scene's own pairs; this guards a hand-made offer.
    if (!contacts_) throw std::logic_error("contact pairs asked for in a scene without Contact statements");
    answer_contacts(*contacts_, pairs, pose_, reply.contacts);
  }
  // A joint beyond its limit is still drawn and probed; said once per joint and session.
  for (const std::string& v : limit_violations(scene_, pose_)) {
    // Keyed by the message's subject, "joint N" (the text before " at ").
    if (warned_joints_.insert(v.substr(0, v.find(" at "))).second && settings_.progress)
      *settings_.progress << scene_.source_file << ": warning: " << v << " at t = " << state.t << " s\n";
  }
  if (schedule_) {
    due_.clear();
    schedule_->push(state.t, state.values, due_);
    for (ScheduledFrame& f : due_) {
      const Pose q = Eigen::Map<const Eigen::VectorXd>(f.q.data(), static_cast<Eigen::Index>(f.q.size()));
      pipeline_->submit(viewer_body_poses(scene_, q), session_dir() / frame_file_name(f.index));
    }
  }
  ++states_;
  if (settings_.on_state) settings_.on_state(sessions_, states_, state);
  report_progress(state.t, false);
  return reply;
}

void SceneService::report_progress(double t, bool force) {
  if (!settings_.progress) return;
  const Clock::time_point now = Clock::now();
  if (!force && now - last_report_ < std::chrono::seconds(1)) return;
  last_report_ = now;
  char line[160];
  std::snprintf(line, sizeof line, "bondsim-visual serve: t = %.6g s, %zu states", t, states_);
  *settings_.progress << line;
  if (schedule_) *settings_.progress << ", " << schedule_->frames_scheduled() << " frames";
  *settings_.progress << std::endl;  // flushed: a watcher sees progress as it happens
}

bool SceneService::end_session(const ipc::SessionSummary& summary) {
  if (!in_session_) {  // rejected, or the client left before its first STATE
    if (settings_.progress)
      *settings_.progress << "bondsim-visual serve: session " << (sessions_ + 1) << " ended ("
                          << ipc::end_name(summary.end) << "): " << summary.message << std::endl;
    return summary.ok();
  }
  in_session_ = false;
  bool frames_ok = true;
  std::string frames_text;
  if (pipeline_) {
    std::string failure;
    try {
      pipeline_->drain();
    } catch (const std::exception& e) {
      frames_ok = false;
      failure = e.what();
    }
    const std::size_t written = pipeline_->frames_written() - frames_before_;
    frames_text = "; " + std::to_string(written) + " frames in " + session_dir().string() +
                  (frames_ok ? "" : " (frame output failed: " + failure + ")");
    schedule_.reset();
  }
  if (settings_.progress) {
    const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
    char timing[96];
    std::snprintf(timing, sizeof timing, " (%zu states in %.2f s)", states_, wall);
    *settings_.progress << "bondsim-visual serve: session " << sessions_ << " ended (" << ipc::end_name(summary.end)
                        << "): " << summary.message << timing << frames_text;
    if (!summary.ok() && pipeline_) *settings_.progress << "; the frames written are kept";
    *settings_.progress << std::endl;
  }
  return summary.ok() && frames_ok;
}

}  // namespace bondsim::visual
