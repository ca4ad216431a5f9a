#pragma once
// Runs a model file of tests/engine/models through the whole engine in process:
// load_model (front end) -> analyse -> compile -> Simulator with the model's run
// defaults, recording every output row and event.

#include <string>
#include <vector>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/solve/simulator.h"
#include "tests/solve/recorder.h"

namespace bondsim::test {

struct EngineRun {
  Recorder rec;
  solve::RunOutcome outcome;
  solve::RunStats stats;
  dae::AnalysisStats analysis;
  std::vector<std::string> warnings;  // analysis and initialisation
};

inline std::string model_path(const std::string& name) {
  return std::string(BONDSIM_ENGINE_MODELS) + "/" + name;
}

// `stop_at_outputs`: every row a converged IDA step (SolverOptions::stop_at_outputs).
inline EngineRun run_model(const std::string& name, bool stop_at_outputs = false) {
  const graph::LoadedModel lm = graph::load_model(model_path(name), {});
  const dae::CompiledDae model(dae::analyse(lm.system));
  const dae::RunDefaults& d = model.dae().defaults;
  solve::SolverOptions opt;
  opt.t_end = d.t_end.value_or(1.0);
  opt.output_interval = d.output_interval.value_or(opt.t_end / 1000);
  opt.rtol = d.rtol.value_or(1e-6);
  opt.atol = d.atol.value_or(1e-8);
  if (d.max_step) opt.max_step = d.max_step;
  opt.stop_at_outputs = stop_at_outputs;
  solve::Simulator sim(model, opt);
  EngineRun r;
  sim.add_observer(r.rec);
  r.outcome = sim.run();
  r.stats = sim.stats();
  r.analysis = model.dae().stats;
  r.warnings = model.dae().warnings;
  for (const auto& w : sim.warnings()) r.warnings.push_back(w);
  return r;
}

// A model given as text (named `file` in its messages), run from 0 to t_end with rows
// every dt at rtol 1e-10, atol 1e-12; `stats`, if given, gets the run's counters.
inline Recorder run_model_text(const std::string& text, const std::string& file, double t_end, double dt,
                               solve::RunStats* stats = nullptr) {
  const graph::LoadedModel lm = graph::load_model_text(text, file, {});
  const dae::CompiledDae model(dae::analyse(lm.system));
  solve::SolverOptions opt;
  opt.t_end = t_end;
  opt.output_interval = dt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  solve::Simulator sim(model, opt);
  Recorder rec;
  sim.add_observer(rec);
  sim.run();
  if (stats) *stats = sim.stats();
  return rec;
}

// Largest |recorded column - exact(t)| over the run.
template <class F>
double max_error(const Recorder& rec, const std::string& column, F exact) {
  double worst = 0.0;
  const std::size_t c = rec.column(column);
  if (c == rec.columns.size()) return 1e300;  // missing column: fail loudly
  for (std::size_t i = 0; i < rec.t.size(); ++i)
    worst = std::max(worst, std::fabs(rec.rows[i][c] - exact(rec.t[i])));
  return worst;
}

}  // namespace bondsim::test
