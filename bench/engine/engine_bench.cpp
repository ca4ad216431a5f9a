// Engine benchmark: wall time, IDA steps, residual and Jacobian evaluations for the
// engine's test models, and a mass-spring chain of growing size with the dense and the
// sparse (KLU) linear solver.  Medians over repetitions; every configuration runs in
// the same process, one after another, so the ratios compare like with like.
//
//   bondsim-engine-bench [--reps N] [--models DIR] [--sizes 10,25,...] [--t-end S]
//
// The command behind the numbers in docs/solver.md is bench/engine/run.sh.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/multibody/builtins.h"
#include "bondsim/solve/simulator.h"
#include "tests/engine/ladder_models.h"

namespace {

using Clock = std::chrono::steady_clock;

// Counts samples and keeps the last one, so output evaluation is paid as in a real run
// but nothing is written (the CSV cost is measured separately by the CLI).
class Sink : public bondsim::solve::Observer {
 public:
  void sample(const bondsim::solve::Sample& s) override {
    ++rows;
    last = s.outputs.empty() ? 0.0 : s.outputs[0];
  }
  long rows = 0;
  double last = 0.0;
};

struct Measure {
  double median_s = 0, min_s = 0, compile_s = 0;
  bondsim::solve::RunStats stats;
  std::size_t unknowns = 0, nnz = 0;
  bool ok = true;
  std::string message;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Measure measure(const bondsim::dae::System& sys, bondsim::solve::SolverOptions opt, int reps) {
  Measure m;
  const auto c0 = Clock::now();
  const bondsim::dae::CompiledDae model(bondsim::dae::analyse(sys));
  m.compile_s = std::chrono::duration<double>(Clock::now() - c0).count();
  m.unknowns = model.size();
  m.nnz = model.jacobian_entries().size();
  std::vector<double> times;
  for (int r = 0; r < reps; ++r) {
    bondsim::solve::Simulator sim(model, opt);
    Sink sink;
    sim.add_observer(sink);
    const auto t0 = Clock::now();
    const auto outcome = sim.run();
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    if (outcome.end != bondsim::solve::RunEnd::Completed) {
      m.ok = false;
      m.message = outcome.message;
      break;
    }
    m.stats = sim.stats();
  }
  m.median_s = median(times);
  m.min_s = *std::min_element(times.begin(), times.end());
  return m;
}

bondsim::solve::SolverOptions defaults_of(const bondsim::dae::System& s) {
  bondsim::solve::SolverOptions o;
  o.t_end = s.defaults.t_end.value_or(1.0);
  o.output_interval = s.defaults.output_interval.value_or(o.t_end / 1000);
  o.rtol = s.defaults.rtol.value_or(1e-6);
  o.atol = s.defaults.atol.value_or(1e-8);
  if (s.defaults.max_step) o.max_step = s.defaults.max_step;
  return o;
}

// N masses in a row, joined by springs (0-junctions) and each damped to the ground; the
// first driven by a sinusoidal force.  Written in the modelling language, so the bench
// also covers what the front end produces for a large bond graph.
std::string chain_model(int n) {
  std::ostringstream m;
  m << "model chain" << n << " {\n  Se drive (e = sin(3 * t));\n";
  for (int i = 1; i <= n; ++i) {
    m << "  1 v" << i << ";\n  I mass" << i << " (1.0);\n  R damp" << i << " (0.05);\n";
    m << "  bond v" << i << " -> mass" << i << ";\n  bond v" << i << " -> damp" << i << ";\n";
    if (i < n) {
      m << "  0 s" << i << ";\n  C spring" << i << " (k = 400, q0 = " << (i % 2 ? 0.01 : -0.01)
        << ");\n  bond v" << i << " -> s" << i << " -> v" << i + 1 << ";\n  bond s" << i
        << " -> spring" << i << ";\n";
    }
  }
  m << "  bond drive -> v1;\n  output x_last_m = mass" << n << ".f;\n}\n";
  return m.str();
}

void row(const std::string& name, const Measure& m, const char* solver) {
  if (!m.ok) {
    std::printf("| %-22s | %-5s | failed: %s |\n", name.c_str(), solver, m.message.c_str());
    return;
  }
  std::printf("| %-22s | %-5s | %5zu | %6zu | %9.3f | %8.3f | %6ld | %7ld | %6ld | %7ld |\n",
              name.c_str(), solver, m.unknowns, m.nnz, 1e3 * m.median_s, 1e3 * m.compile_s,
              m.stats.steps, m.stats.residual_evals, m.stats.jacobian_evals,
              m.stats.nonlinear_iters);
}

void header() {
  std::printf("| %-22s | %-5s | %5s | %6s | %9s | %8s | %6s | %7s | %6s | %7s |\n", "model",
              "LS", "n", "nnz", "run ms", "setup ms", "steps", "res ev", "jac ev", "newton");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|\n", "------------------------", "-------",
              "-------", "--------", "-----------", "----------", "--------", "---------",
              "--------", "---------");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bondsim engine benchmark"};
  int reps = 7;
  std::string models = BONDSIM_BENCH_MODELS;
  std::vector<int> sizes = {2, 4, 8, 16, 32, 64, 100, 200, 400};
  double chain_t_end = 10.0;
  bool skip_models = false, skip_dense = false;
  app.add_option("--reps", reps, "repetitions per configuration (median reported)");
  app.add_option("--models", models, "folder of the test models");
  app.add_option("--sizes", sizes, "chain sizes")->delimiter(',');
  app.add_option("--t-end", chain_t_end, "simulated time of the chain runs, s");
  app.add_flag("--skip-models", skip_models, "only the chains");
  app.add_flag("--skip-dense", skip_dense, "chains with KLU only");
  CLI11_PARSE(app, argc, argv);
  bondsim::multibody::register_multibody_builtins(bondsim::graph::builtin_registry());

  if (!skip_models) std::printf("## Test models (model defaults; median of %d runs)\n\n", reps);
  if (!skip_models) header();
  for (const char* name : {"msd_free", "msd_forced", "tf_gy_chain", "junction_network",
                           "dc_motor_gear", "scotch_yoke", "flow_driven_inertia", "bouncing_mass"}) {
    if (skip_models) break;
    const auto path = std::filesystem::path(models) / (std::string(name) + ".bgm");
    const auto lm = bondsim::graph::load_model(path, {});
    const Measure m = measure(lm.system, defaults_of(lm.system), reps);
    row(name, m, m.stats.linear_solver.c_str());
    std::fflush(stdout);
  }
  // The paper's two models, with their own run settings: 25 s and 1 s, rows
  // every 1 ms.
  for (const char* name : {"abb_irb1600", "impact_pendulum"}) {
    if (skip_models) break;
    const auto path = std::filesystem::path(models) / ".." / ".." / ".." / "models" / (std::string(name) + ".bgm");
    if (!std::filesystem::exists(path)) continue;
    const auto lm = bondsim::graph::load_model(path, {});
    const Measure m = measure(lm.system, defaults_of(lm.system), reps);
    row(name, m, m.stats.linear_solver.c_str());
    if (m.ok)
      std::printf("|   %s: real-time factor %.0f (simulated %g s in %.3f s, median) |\n", name,
                  defaults_of(lm.system).t_end / m.median_s, defaults_of(lm.system).t_end, m.median_s);
    std::fflush(stdout);
  }
  // Event actions: the relay with hysteresis over 5000 s (about 200 switchings), the
  // events (root-found crossings) and the when blocks fired per second of wall time.
  if (!skip_models) {
    const auto lm = bondsim::graph::load_model(std::filesystem::path(models) / "relay_heater.bgm", {});
    bondsim::solve::SolverOptions opt = defaults_of(lm.system);
    opt.t_end = 5000;
    const Measure m = measure(lm.system, opt, reps);
    row("relay_heater 5000 s", m, m.stats.linear_solver.c_str());
    if (m.ok)
      std::printf("|   relay_heater: %ld events (%ld when actions) in %.3f ms: %.0f events/s (median) |\n",
                  m.stats.events, m.stats.when_fired, 1e3 * m.median_s,
                  static_cast<double>(m.stats.events) / m.median_s);
    std::fflush(stdout);
  }

  // Arrays of components: the 50-section RC ladder built with `Section s[N]` and `for`
  // against the same ladder written section by section (the same equations: the same
  // speed expected).
  if (!skip_models) {
    bondsim::solve::SolverOptions opt;
    opt.t_end = 0.5;
    opt.output_interval = 0.001;
    opt.rtol = 1e-8;
    opt.atol = 1e-10;
    const auto arrays = bondsim::graph::load_model_text(bondsim::test::ladder_with_arrays(50), "ladder.bgm", {});
    const auto hand = bondsim::graph::load_model_text(bondsim::test::ladder_by_hand(50), "ladder.bgm", {});
    const Measure ma = measure(arrays.system, opt, reps), mh = measure(hand.system, opt, reps);
    row("ladder 50 arrays", ma, ma.stats.linear_solver.c_str());
    row("ladder 50 by hand", mh, mh.stats.linear_solver.c_str());
    if (ma.ok && mh.ok) std::printf("|   arrays / by hand time = %.2f |\n", ma.median_s / mh.median_s);
    std::fflush(stdout);
  }

  std::printf("\n## Mass-spring chain, %g s, output every 10 ms, rtol 1e-6, atol 1e-8 (median of %d)\n\n",
              chain_t_end, reps);
  header();
  for (int n : sizes) {
    const auto lm = bondsim::graph::load_model_text(chain_model(n), "chain.bgm", {});
    bondsim::solve::SolverOptions opt;
    opt.t_end = chain_t_end;
    opt.output_interval = 0.01;
    opt.rtol = 1e-6;
    opt.atol = 1e-8;
    opt.linear_solver = bondsim::solve::LinearSolverKind::Dense;
    Measure dense;
    dense.ok = false;
    dense.message = "skipped";
    if (!skip_dense) dense = measure(lm.system, opt, reps);
    opt.linear_solver = bondsim::solve::LinearSolverKind::Sparse;
    const Measure klu = measure(lm.system, opt, reps);
    const std::string name = "chain " + std::to_string(n);
    row(name, dense, "dense");
    row(name, klu, "klu");
    if (dense.ok && klu.ok)
      std::printf("|   dense / klu time = %.2f |\n", dense.median_s / klu.median_s);
    std::fflush(stdout);
  }
  return 0;
}
