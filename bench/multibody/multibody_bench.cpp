// Multibody benchmark: wall time and real-time factor of the paper's two models at
// their own defaults (the IRB 1600: 25 s, output every 1 ms; the impact pendulum: 1 s,
// 1 ms), with IDA's statistics; medians over repetitions, in one process, next to a
// baseline measured the same way in the same run (a planar pendulum DAE, 25 s).  The
// outputs are evaluated at every output time as in a real run but not written (the
// CLI's CSV cost is measured by run.sh).  The IRB 1600 runs twice more, with the
// projection after every step off and on (SolverOptions::project_steps, `--projection`),
// those repetitions interleaved, and their ratio is printed: what keeping the joints'
// position level and the orientations on their invariants costs.
//
//   bondsim-multibody-bench [--reps N] [--root DIR]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <string>
#include <vector>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/multibody/builtins.h"
#include "bondsim/solve/simulator.h"

namespace {

using Clock = std::chrono::steady_clock;

// This process's CPU time: less disturbed than wall time when other jobs share the
// machine (the medians of both are printed).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

class CountingSink : public bondsim::solve::Observer {
 public:
  bool needs_state() const override { return false; }  // like the CSV sink: outputs only
  void sample(const bondsim::solve::Sample& s) override {
    ++rows;
    if (!s.outputs.empty()) last = s.outputs[0];
  }
  long rows = 0;
  double last = 0.0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Result {
  std::string name;
  double t_end = 0.0, load_s = 0.0, median_s = 0.0, min_s = 0.0, median_cpu_s = 0.0;
  std::size_t unknowns = 0;
  bondsim::solve::RunStats stats;
  bool ok = true;
  std::string message;
};

// One model in several solver settings (`variants`: a name and whether to project after
// every step), the repetitions interleaved so that a change in the machine's load
// touches every variant alike.
std::vector<Result> bench(const std::string& path, const std::vector<std::pair<std::string, bool>>& variants,
                          int reps) {
  const auto l0 = Clock::now();
  const auto loaded = bondsim::graph::load_model(path, {});
  const bondsim::dae::CompiledDae model(bondsim::dae::analyse(loaded.system));
  const double load_s = std::chrono::duration<double>(Clock::now() - l0).count();
  const auto& d = model.dae().defaults;
  bondsim::solve::SolverOptions opt;
  opt.t_end = d.t_end.value_or(1.0);
  opt.output_interval = d.output_interval.value_or(opt.t_end / 1000);
  opt.rtol = d.rtol.value_or(1e-6);
  opt.atol = d.atol.value_or(1e-8);
  if (d.max_step) opt.max_step = d.max_step;
  std::vector<Result> results(variants.size());
  std::vector<std::vector<double>> times(variants.size()), cpu(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    results[v].name = variants[v].first;
    results[v].load_s = load_s;
    results[v].unknowns = model.size();
    results[v].t_end = opt.t_end;
  }
  for (int k = 0; k < reps; ++k)
    for (std::size_t v = 0; v < variants.size(); ++v) {
      Result& r = results[v];
      if (!r.ok) continue;
      bondsim::solve::SolverOptions o = opt;
      o.project_steps = variants[v].second;
      bondsim::solve::Simulator sim(model, o);
      CountingSink sink;
      sim.add_observer(sink);
      const auto t0 = Clock::now();
      const double c0 = cpu_seconds();
      const auto outcome = sim.run();
      times[v].push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      cpu[v].push_back(cpu_seconds() - c0);
      if (outcome.end != bondsim::solve::RunEnd::Completed) {
        r.ok = false;
        r.message = outcome.message;
        continue;
      }
      r.stats = sim.stats();
      std::fprintf(stderr, "\r%s: repetition %d/%d", r.name.c_str(), k + 1, reps);
    }
  std::fprintf(stderr, "\n");
  for (std::size_t v = 0; v < variants.size(); ++v) {
    results[v].median_s = median(times[v]);
    results[v].median_cpu_s = median(cpu[v]);
    results[v].min_s = *std::min_element(times[v].begin(), times[v].end());
  }
  return results;
}

Result bench(const std::string& name, const std::string& path, int reps) {
  return bench(path, {{name, true}}, reps).front();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bondsim multibody benchmark (the paper's models at their own defaults)"};
  int reps = 7;
  std::string root = BONDSIM_SOURCE_DIR;
  app.add_option("--reps", reps, "repetitions per model (median reported)")->check(CLI::PositiveNumber);
  app.add_option("--root", root, "project root (models/ and bench/multibody/ below it)");
  CLI11_PARSE(app, argc, argv);
  bondsim::multibody::register_multibody_builtins(bondsim::graph::builtin_registry());

  std::vector<Result> results;
  results.push_back(bench("planar pendulum DAE (baseline)", root + "/bench/multibody/planar_pendulum.bgm", reps));
  results.push_back(bench("IRB 1600", root + "/models/abb_irb1600.bgm", reps));
  results.push_back(bench("impact pendulum", root + "/models/impact_pendulum.bgm", reps));
  const std::vector<Result> projection = bench(
      root + "/models/abb_irb1600.bgm", {{"IRB 1600, --projection off", false}, {"IRB 1600, --projection on", true}}, reps);
  results.insert(results.end(), projection.begin(), projection.end());
  const double baseline = results[0].median_s;

  std::printf("| model | unknowns | t_end s | median wall s | min s | median CPU s | real-time factor | / baseline |"
              " load+compile s | steps | residuals | Jacobians | factorizations | Newton iters | err-test fails |"
              " events |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : results) {
    if (!r.ok) {
      std::printf("| %s | failed: %s |\n", r.name.c_str(), r.message.c_str());
      continue;
    }
    std::printf("| %s | %zu | %g | %.4f | %.4f | %.4f | %.0f | %.1f | %.3f | %ld | %ld | %ld | %ld | %ld | %ld | %ld |\n",
                r.name.c_str(), r.unknowns, r.t_end, r.median_s, r.min_s, r.median_cpu_s, r.t_end / r.median_s,
                r.median_s / baseline, r.load_s, r.stats.steps, r.stats.residual_evals, r.stats.jacobian_evals,
                r.stats.linear_setups, r.stats.nonlinear_iters, r.stats.error_test_fails, r.stats.events);
  }
  if (projection[0].ok && projection[1].ok)
    std::printf("\nIRB 1600 projection on / off: %.3f (median wall), %.3f (median CPU); constraint drift %.3g / %.3g\n",
                projection[1].median_s / projection[0].median_s, projection[1].median_cpu_s / projection[0].median_cpu_s,
                projection[1].stats.constraint_drift, projection[0].stats.constraint_drift);
  std::printf("\nmedian of %d repetitions each (real-time factor = t_end / median wall), outputs evaluated at every\n"
              "output time but not written; / baseline = median wall over the planar pendulum's\n", reps);
  return 0;
}
