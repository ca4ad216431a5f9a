#pragma once
// The co-simulation side of one `bondsim run` (docs/cosimulation.md): starts the
// visualizer if asked (--with-visual), connects to it and performs the handshake, puts
// the received columns in front of the results sink, and after the run waits for the
// visualizer it started and reports how it ended.
//
// A model with an ipc block run without a visualizer still gets its received columns,
// NaN throughout (received_columns.h): the ipc block is inactive.

#include <memory>
#include <string>

#include "bondsim/cli/cosim_options.h"
#include "bondsim/cli/visual_process.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/sinks/ipc_exchange.h"
#include "bondsim/sinks/received_columns.h"
#include "bondsim/solve/options.h"
#include "bondsim/solve/simulator.h"

namespace bondsim::cli {

class CosimSession {
 public:
  // Throws SourceError (no ipc block, bad signal names), ipc::Error (connect failed,
  // handshake rejected, ...), std::runtime_error (the visualizer cannot be started).
  CosimSession(const CosimArgs& args, const std::string& model_file, const dae::CompiledDae& model,
               const solve::SolverOptions& options);
  ~CosimSession();

  // Where the solver's rows go: through the received columns if the model has an ipc
  // block, else straight to `sink`.
  solve::Observer& rows(solve::Observer& sink);
  solve::InputExchange* exchange() { return exchange_.get(); }

  // After Simulator::run threw VisualLost (the visualizer was lost, --on-visual-loss
  // stop): ends the rows (all written, complete) and returns the outcome to report.
  solve::RunOutcome after_loss(const sinks::VisualLost& lost);
  // After the run: waits for a visualizer we started (it got BYE) and reports its exit.
  // False if it did not end well and the run should fail for it.
  bool finish();

 private:
  std::string started_text() const;

  const CosimArgs& args_;
  const dae::CompiledDae& model_;
  std::string pipe_;  // of a visualizer we started
  bool loss_reported_ = false;  // after_loss() named how the visualizer ended
  std::unique_ptr<VisualProcess> process_;
  std::unique_ptr<sinks::IpcExchange> exchange_;
  std::unique_ptr<sinks::ReceivedColumns> rows_;
};

}  // namespace bondsim::cli
