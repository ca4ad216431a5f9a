#pragma once
// Runs a multibody model file through the whole engine in process (load_model with the
// multibody builtins -> analyse -> compile -> Simulator with the model's run defaults)
// and records every output row and event, plus the orthonormality drift of every
// body's integrated rotation matrix (max over bodies and output times of the largest
// entry of |R^T R - I|), read from the solver's unknowns named BODY.R[i,j].

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/multibody/body_info.h"
#include "bondsim/multibody/builtins.h"
#include "bondsim/solve/simulator.h"

namespace bondsim::testing {

inline std::string project_path(const std::string& relative) {
  return std::string(BONDSIM_SOURCE_DIR) + "/" + relative;
}

class MultibodyRecorder : public solve::Observer {
 public:
  explicit MultibodyRecorder(const dae::CompiledDae& model) {
    // BODY.R[i,j] -> slot, for every body with all nine entries among the unknowns.
    std::map<std::string, std::array<int, 9>> found;
    for (std::size_t k = 0; k < model.size(); ++k) {
      const auto& u = model.dae().unknowns[k];
      if (u.order != 0) continue;
      const auto at = u.name.rfind(".R[");
      if (at == std::string::npos || u.name.size() != at + 7) continue;  // ".R[i,j]"
      const int i = u.name[at + 3] - '1', j = u.name[at + 5] - '1';
      if (i < 0 || i > 2 || j < 0 || j > 2) continue;
      auto& slots = found.try_emplace(u.name.substr(0, at), std::array<int, 9>{-1, -1, -1, -1, -1, -1, -1, -1, -1})
                        .first->second;
      slots[static_cast<std::size_t>(3 * i + j)] = static_cast<int>(k);
    }
    for (const auto& [name, slots] : found)
      if (std::none_of(slots.begin(), slots.end(), [](int s) { return s < 0; })) rotations_.push_back(slots);
  }

  std::vector<std::string> columns;
  std::vector<double> t;
  std::vector<std::vector<double>> rows;
  std::vector<std::pair<double, std::string>> events;
  double orthonormality_drift = 0.0;  // max |R^T R - I| entry over bodies and outputs
  // Rotation matrices whose drift was measured and finite (a NaN would not raise the
  // maximum): every body at every output when the drift covers the whole run.
  std::size_t rotations_measured = 0;
  std::size_t bodies_with_rotation() const { return rotations_.size(); }

  void begin(const solve::RunHeader& h) override { columns = h.columns; }
  void sample(const solve::Sample& s) override {
    t.push_back(s.t);
    rows.emplace_back(s.outputs.begin(), s.outputs.end());
    for (const auto& slots : rotations_) {
      Eigen::Matrix3d R;
      for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = s.y[static_cast<std::size_t>(slots[static_cast<std::size_t>(k)])];
      const double e = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      orthonormality_drift = std::max(orthonormality_drift, e);
      if (std::isfinite(e)) ++rotations_measured;
    }
  }
  void event(double time, const std::string& what) override { events.emplace_back(time, what); }

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    throw std::out_of_range("no result column " + name);
  }
  double at(std::size_t row, const std::string& name) const { return rows[row][column(name)]; }

 private:
  std::vector<std::array<int, 9>> rotations_;
};

struct MultibodyRun {
  std::vector<multibody::RigidBodyInfo> bodies;
  solve::RunOutcome outcome;
  solve::RunStats stats;
  std::vector<std::string> warnings;
  // Filled by the recorder:
  std::vector<std::string> columns;
  std::vector<double> t;
  std::vector<std::vector<double>> rows;
  std::vector<std::pair<double, std::string>> events;
  double orthonormality_drift = 0.0;
  std::size_t rotations_measured = 0;  // see MultibodyRecorder
  std::size_t rotating_bodies = 0;

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    throw std::out_of_range("no result column " + name);
  }
  double at(std::size_t row, const std::string& name) const { return rows[row][column(name)]; }
};

// `model`: relative to the project root (e.g. "models/impact_pendulum.bgm").
// `t_end` < 0: the model's own; otherwise a shorter run with the same defaults.
inline MultibodyRun run_multibody_model(const std::string& model, const graph::LoadOptions& options = {},
                                        double t_end = -1.0, bool project_steps = false) {
  multibody::register_multibody_builtins(graph::builtin_registry());
  const graph::LoadedModel lm = graph::load_model(project_path(model), options);
  const dae::CompiledDae compiled(dae::analyse(lm.system));
  const dae::RunDefaults& d = compiled.dae().defaults;
  solve::SolverOptions opt;
  opt.t_end = t_end >= 0.0 ? t_end : d.t_end.value_or(1.0);
  opt.output_interval = d.output_interval.value_or(opt.t_end / 1000);
  opt.rtol = d.rtol.value_or(1e-6);
  opt.atol = d.atol.value_or(1e-8);
  if (d.max_step) opt.max_step = d.max_step;
  opt.project_steps = project_steps;
  solve::Simulator sim(compiled, opt);
  MultibodyRecorder rec(compiled);
  sim.add_observer(rec);
  MultibodyRun r;
  r.bodies = multibody::rigid_bodies(lm.system);
  r.outcome = sim.run();
  r.stats = sim.stats();
  r.warnings = compiled.dae().warnings;
  for (const auto& w : sim.warnings()) r.warnings.push_back(w);
  r.columns = rec.columns;
  r.t = std::move(rec.t);
  r.rows = std::move(rec.rows);
  r.events = std::move(rec.events);
  r.orthonormality_drift = rec.orthonormality_drift;
  r.rotations_measured = rec.rotations_measured;
  r.rotating_bodies = rec.bodies_with_rotation();
  return r;
}

}  // namespace bondsim::testing
