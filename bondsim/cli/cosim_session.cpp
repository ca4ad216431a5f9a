#include "bondsim/cli/cosim_session.h"

#include <sys/wait.h>

#include <algorithm>
#include <iostream>

#include "bondsim/dae/contact_signals.h"
#include "diagnostics/source_error.h"
#include "ipc/protocol/error.h"
#include "ipc/session/endpoint.h"

namespace bondsim::cli {

namespace {

// A visualizer we start loads its scene (meshes) before it serves; it is watched
// meanwhile, so a failure to start is reported at once, not after this.
constexpr std::chrono::seconds kStartupTimeout{30};
// After BYE it finishes its frames; beyond this it is stopped.
constexpr std::chrono::seconds kExitTimeout{60};

std::chrono::milliseconds millis(double s) { return std::chrono::milliseconds(static_cast<long long>(s * 1000.0)); }

// Without a visualizer the received contact signals keep their initial values, so a
// contact component driven by them gives no force at all: the bodies would pass through
// each other with nothing said.  A run like that is refused at the first pair's
// `receive contact` statement unless --without-contacts asks for it.
void refuse_unanswered_contacts(const dae::IndexOneDae& m) {
  if (!m.ipc || m.ipc->contacts.empty()) return;
  const std::string& pair = m.ipc->contacts.front();
  SourceLoc where = m.ipc->where;
  for (const dae::Input& in : m.inputs)
    if (in.name == pair + std::string(dae::kContactSignalSuffixes[0])) where = in.where;
  throw SourceError(where,
                    "found 'receive contact " + pair +
                        ";' with no visualizer to answer it, expected --with-visual SCRIPT or --visual "
                        "[NAME|HOST:PORT] (without the scene's geometry the contact gives no force; "
                        "--without-contacts runs it so, the received columns NaN)");
}

}  // namespace

CosimSession::CosimSession(const CosimArgs& args, const std::string& model_file, const dae::CompiledDae& model,
                           const solve::SolverOptions& options)
    : args_(args), model_(model) {
  if (!args.wanted()) {
    if (!args.without_contacts) refuse_unanswered_contacts(model.dae());
    return;
  }
  const dae::IndexOneDae& m = model.dae();
  if (!m.ipc)
    throw SourceError(SourceLoc{model_file, 0, 0},
                          "found no ipc block in model " + m.name + ", expected one for " +
                              (args.visual_given ? "--visual" : "--with-visual") +
                              " (the signals to send and receive; docs/modelling-language.md)");
  sinks::IpcExchangeSettings s;
  s.mode = args.exchange == "streaming" ? sinks::ExchangeMode::Streaming : sinks::ExchangeMode::LockStep;
  s.on_loss = args.on_loss == "continue" ? sinks::OnVisualLoss::Continue : sinks::OnVisualLoss::Stop;
  s.reply_timeout = millis(args.timeout_s);
  s.connect_timeout = millis(args.timeout_s);
  s.window = args.window;
  s.output_interval = options.output_interval;
  if (!args.with_visual.empty()) {
    pipe_ = unique_pipe_name();
    const std::string& pipe = pipe_;
    std::vector<std::string> argv{"serve", args.with_visual, "--pipe", pipe};
    if (!args.frames.empty()) argv.insert(argv.end(), {"--frames", args.frames, "--fps", std::to_string(args.fps)});
    if (!args.size.empty()) argv.insert(argv.end(), {"--size", args.size});
    if (!args.view.empty()) argv.insert(argv.end(), {"--view", args.view});
    argv.insert(argv.end(), args.visual_options.begin(), args.visual_options.end());
    process_ = std::make_unique<VisualProcess>(find_visual_executable(), argv);
    std::cerr << "bondsim: started bondsim-visual (pid " << process_->pid() << ") on pipe '" << pipe << "'"
              << std::endl;
    s.endpoint = ipc::parse_endpoint(pipe);
    s.connect_timeout = std::max(s.connect_timeout, std::chrono::milliseconds(kStartupTimeout));
    s.peer_alive = [this] { return process_->running(); };
  } else {
    std::string where = args.visual;
    if (where.empty()) where = m.ipc->server.empty() ? m.name : m.ipc->server;
    s.endpoint = ipc::parse_endpoint(where);
  }
  try {
    exchange_ = std::make_unique<sinks::IpcExchange>(m, std::move(s));
  } catch (const std::exception& e) {
    // A visualizer that refused the handshake waits on for another client (a refused
    // handshake is not its session); ours will get none: stop it, then say how it ended.
    const auto* refused = dynamic_cast<const ipc::Error*>(&e);
    if (process_ && refused && refused->kind() == ipc::Error::Kind::Rejected) process_->stop();
    if (process_ && process_->wait_for(std::chrono::milliseconds(500)))
      throw std::runtime_error(std::string(e.what()) + " (" + started_text() + ")");
    throw;
  }
  std::cerr << "bondsim: exchanging with " << exchange_->peer() << " (" << args.exchange << ")" << std::endl;
}

CosimSession::~CosimSession() {
  if (!process_) return;
  rows_.reset();
  exchange_.reset();  // a visualizer still serving sees the end of the stream
  process_.reset();   // stopped if it is still running, and reaped
  // One killed by SIGKILL could not remove its FIFOs: they are ours to remove.
  remove_dead_server_pipe(pipe_);
}

std::string CosimSession::started_text() const {
  if (!process_) return "";
  const auto st = process_->status();
  return "bondsim-visual (pid " + std::to_string(process_->pid()) + ") " +
         (st ? VisualProcess::describe(*st) : std::string("is still running"));
}

solve::Observer& CosimSession::rows(solve::Observer& sink) {
  if (!model_.dae().ipc) return sink;
  rows_ = std::make_unique<sinks::ReceivedColumns>(sink, sinks::ReceivedColumns::columns_of(model_.dae()),
                                                   exchange_.get());
  return *rows_;
}

solve::RunOutcome CosimSession::after_loss(const sinks::VisualLost& lost) {
  solve::RunOutcome out;
  out.end = solve::RunEnd::Failed;
  out.t_reached = lost.t();
  out.message = lost.what();
  // A visualizer we started has usually died by now: say how.
  if (process_ && process_->wait_for(std::chrono::milliseconds(200))) {
    out.message += " (" + started_text() + ")";
    loss_reported_ = true;
  }
  if (rows_) rows_->end(out.end, out.t_reached);
  return out;
}

bool CosimSession::finish() {
  if (!process_) return true;
  if (!process_->wait_for(kExitTimeout)) {
    std::cerr << "bondsim: error: bondsim-visual (pid " << process_->pid() << ") did not exit within "
              << kExitTimeout.count() << " s of the session's end; stopping it" << std::endl;
    return false;  // the destructor stops it
  }
  const int st = *process_->status();
  if (loss_reported_) return false;
  const bool ok = WIFEXITED(st) && WEXITSTATUS(st) == 0;
  const bool tolerated = exchange_ && exchange_->lost() && args_.on_loss == "continue";
  std::cerr << "bondsim: " << (ok ? "" : tolerated ? "warning: " : "error: ") << started_text() << std::endl;
  return ok || tolerated;
}

}  // namespace bondsim::cli
