// `bondsim run MODEL [--t-end S] [--output-interval S] [--rtol R] [--atol A] --out FILE.csv`
//   [--visual NAME|HOST:PORT | --with-visual SCRIPT ...]: co-simulation (cosim_options.h)
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "bondsim/cli/commands.h"
#include "bondsim/cli/cosim_options.h"
#include "bondsim/cli/cosim_session.h"
#include "bondsim/cli/interrupt.h"
#include "bondsim/cli/model_args.h"
#include "bondsim/cli/progress.h"
#include "bondsim/cli/run_settings.h"
#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/sinks/csv_sink.h"
#include "bondsim/sinks/event_log.h"
#include "bondsim/solve/simulator.h"

namespace bondsim::cli {

namespace {

struct RunArgs {
  ModelArgs model;
  RunOverrides overrides;
  std::string out;
  std::string events;
  bool stats = false;
  std::string linear = "auto";
  std::size_t sparse_threshold = solve::SolverOptions{}.sparse_threshold;
  std::string error_test = "states";
  std::string newton_rate = "step";
  std::string klu_pivots = "first";
  std::string projection = "off";
  bool stop_at_outputs = false;
  long max_steps = solve::SolverOptions{}.max_steps;
  CosimArgs cosim;
};

int run_command(const RunArgs& a) {
  install_stop_handlers();
  const graph::LoadedModel loaded = graph::load_model(a.model.model, load_options(a.model));
  const dae::CompiledDae model(dae::analyse(loaded.system));
  for (const auto& w : model.dae().warnings) std::cerr << "bondsim: warning: " << w << "\n";

  solve::SolverOptions opt = resolve_settings(model.dae().defaults, a.overrides);
  opt.stop_request = &stop_signal();
  opt.sparse_threshold = a.sparse_threshold;
  if (a.linear == "dense") opt.linear_solver = solve::LinearSolverKind::Dense;
  if (a.linear == "klu") opt.linear_solver = solve::LinearSolverKind::Sparse;
  opt.suppress_algebraic = a.error_test == "states";
  opt.fresh_newton_rate = a.newton_rate == "step";
  opt.klu_pivot_every_setup = a.klu_pivots == "every";
  opt.project_steps = a.projection == "on";
  opt.stop_at_outputs = a.stop_at_outputs;
  opt.max_steps = a.max_steps;

  // Connected (and the visualizer started) before the CSV is created: a failure here
  // leaves an earlier results file as it was.
  CosimSession cosim(a.cosim, a.model.model, model, opt);
  sinks::CsvSink csv(a.out);
  Progress progress;
  solve::Simulator sim(model, opt);
  sim.add_observer(cosim.rows(csv));
  sim.add_observer(progress);
  std::optional<sinks::EventLog> events;
  if (!a.events.empty()) sim.add_observer(events.emplace(a.events));
  sim.set_exchange(cosim.exchange());
  solve::RunOutcome outcome;
  try {
    outcome = sim.run();
  } catch (const sinks::VisualLost& lost) {
    outcome = cosim.after_loss(lost);
    progress.end(outcome.end, outcome.t_reached);
  }
  const bool visual_ok = cosim.finish();
  for (const auto& w : sim.warnings()) std::cerr << "bondsim: warning: " << w << "\n";
  if (a.stats) std::cout << sim.stats().format() << std::flush;

  const std::string rows = std::to_string(csv.rows()) + " rows written to " + a.out;
  switch (outcome.end) {
    case solve::RunEnd::Completed:
      return visual_ok ? 0 : 1;
    case solve::RunEnd::Interrupted: {
      const int sig = stop_signal().load();
      std::cerr << "bondsim: interrupted by " << signal_name(sig) << " at t = " << outcome.t_reached
                << " s; " << rows << "\n";
      return 128 + sig;
    }
    case solve::RunEnd::Failed:
      std::cerr << "bondsim: error: " << outcome.message << "; " << rows << "\n";
      return 1;
  }
  return 1;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "simulate a model and stream its outputs to a CSV file");
  add_model_args(*sub, a->model);
  sub->add_option("--t-end", a->overrides.t_end, "end time, s (default: the model's run t_end)");
  sub->add_option("--output-interval", a->overrides.output_interval,
                  "time between output rows, s (default: the model's, else t_end/1000)");
  sub->add_option("--rtol", a->overrides.rtol, "relative tolerance (default: the model's, else 1e-6)");
  sub->add_option("--atol", a->overrides.atol, "absolute tolerance (default: the model's, else 1e-8)");
  sub->add_option("--out", a->out, "CSV file for the results (t_s and the model's outputs)")
      ->required();
  sub->add_option("--events", a->events,
                  "CSV file for the events: t_s and the relation that crossed, one row each");
  sub->add_flag("--stats", a->stats, "print solver statistics when the run ends");
  sub->add_option("--linear-solver", a->linear, "auto (by size), dense or klu")
      ->check(CLI::IsMember({"auto", "dense", "klu"}));
  sub->add_option("--sparse-threshold", a->sparse_threshold,
                  "with auto: use KLU from this many unknowns on");
  sub->add_option("--error-test", a->error_test,
                  "unknowns in IDA's local error test: states (algebraic ones suppressed) or all")
      ->check(CLI::IsMember({"states", "all"}));
  sub->add_option("--newton-rate", a->newton_rate,
                  "Newton convergence rate: estimated in each step, or carried over as IDA does")
      ->check(CLI::IsMember({"step", "ida"}));
  sub->add_option("--klu-pivots", a->klu_pivots,
                  "KLU: pivot at the first factorisation after a restart and refactor with those "
                  "pivots (first), or pivot afresh at every factorisation (every)")
      ->check(CLI::IsMember({"first", "every"}));
  sub->add_option("--projection", a->projection,
                  "after every step, put the states back onto the constraints and invariants (on), "
                  "or only at the start and restarts (off, the default)")
      ->check(CLI::IsMember({"on", "off"}));
  sub->add_flag("--stop-at-outputs", a->stop_at_outputs,
               "end an IDA step at every row, so rows satisfy the equations to the Newton "
               "tolerance (default: rows between steps are interpolated)");
  sub->add_option("--max-steps", a->max_steps,
                  "budget of IDA steps for the whole run; 0: no budget (default 10000000)")
      ->check(CLI::NonNegativeNumber);
  add_cosim_options(*sub, a->cosim);
  sub->callback([a, &exit_code] { exit_code = run_command(*a); });
}

}  // namespace bondsim::cli
