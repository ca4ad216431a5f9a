#pragma once
// The IPC component's runtime in the dynamics (the paper's ring): at every exchange time
// the solver hands it the values the model sends (solve/observer.h, InputExchange); it
// sends them to the visualizer as STATE and writes the probe coordinates (and the first
// point of each contact pair asked for, ipc_layout.h) that come back into the model's
// received inputs.  docs/cosimulation.md describes the whole.
//
//  - Lock-step (default): each STATE waits for its own PROBE, so the values of the row
//    at time t are the visualizer's answer to the joint values at t: no time shift.
//  - Streaming: STATEs go out without waiting (at most `window` unanswered); replies are
//    matched by sequence number as they arrive.  The model's inputs take the newest
//    reply there is (a delayed signal, as in the paper); the result rows get each
//    exchange's own reply through ReceivedColumns (received_columns.h), which holds
//    rows until it has arrived.
//
// Every exchange is numbered (seq 1, 2, ...) and its reply kept until the rows have
// taken it.  If the visualizer is lost (died, stopped answering, broke the protocol),
// the exchanges without a reply get NaN; then either exchange() throws VisualLost (the
// run stops; the rows written so far stay) or the run continues without the
// visualizer: received values are NaN from then on and the model's inputs keep their
// last received values.

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "bondsim/dae/analysis.h"
#include "bondsim/sinks/ipc_layout.h"
#include "bondsim/solve/observer.h"
#include "ipc/protocol/error.h"
#include "ipc/session/client.h"
#include "ipc/session/endpoint.h"

namespace bondsim::sinks {

enum class ExchangeMode { LockStep, Streaming };
enum class OnVisualLoss { Stop, Continue };

struct IpcExchangeSettings {
  ipc::Endpoint endpoint;
  ExchangeMode mode = ExchangeMode::LockStep;
  OnVisualLoss on_loss = OnVisualLoss::Stop;
  std::chrono::milliseconds connect_timeout{5000};  // for the visualizer to appear
  std::chrono::milliseconds reply_timeout{5000};    // for each awaited answer
  std::size_t window = 64;                          // streaming: STATEs in flight
  // The run's output interval: an exchange interval equal to it (to 1e-9 relative)
  // exchanges at the output times themselves, the end time included, so every row
  // has its own exchange.
  double output_interval = 0.0;
  // While connecting: false stops waiting at once (a visualizer we started has died).
  std::function<bool()> peer_alive;
  // What happened, one line each (loss, continuing); default: stderr.
  std::function<void(const std::string&)> report;
};

// Thrown by exchange() when the visualizer is lost and the run is to stop.
class VisualLost : public std::runtime_error {
 public:
  VisualLost(double t, const std::string& what) : std::runtime_error(what), t_(t) {}
  double t() const { return t_; }  // the exchange time at which the loss was noticed

 private:
  double t_;
};

class IpcExchange : public solve::InputExchange {
 public:
  // Connects and performs the handshake.  Throws ipc::Error (connect failed, rejected,
  // ...) or SourceError (send/receive names, ipc_layout.h).
  IpcExchange(const dae::IndexOneDae& model, IpcExchangeSettings settings);
  ~IpcExchange() override;

  double interval() const override;
  // Only if the model's equations read a received input (else the received values only
  // feed result columns, and the solver need not stop at exchanges).
  bool affects_solution() const override { return restart_on_change_; }
  bool exchange(double t, std::span<const double> sends, std::span<double> inputs) override;
  // A reply was applied to the inputs by the last exchange (lock-step: its own).
  bool answered() const override { return answered_; }
  // A model that receives contacts is also exchanged at its events (contact onset).
  bool exchange_at_events() const override { return !layout_.contacts.empty(); }

  // For the rows (received_columns.h).  The latest exchange's seq (0 before the first).
  std::uint64_t last_seq() const { return seq_; }
  // The received values (one per receive, in the model's order) of exchange `seq`, or
  // null while its reply is outstanding.  Precondition: seq was exchanged and not
  // forgotten.
  const double* values_of(std::uint64_t seq) const;
  // Drops the replies of exchanges before `seq` (the rows have taken them).
  void forget_before(std::uint64_t seq);

  // Ends the session: waits for the replies in flight (streaming), says BYE and waits
  // for the visualizer's.  A failure here counts as a loss (reported, values NaN), never
  // thrown.  Idempotent.
  void finish();

  const IpcLayout& layout() const { return layout_; }
  const std::string& peer() const { return peer_; }
  bool lost() const { return lost_; }
  const std::string& loss_message() const { return loss_message_; }

 private:
  struct Entry {
    std::uint64_t seq = 0;
    std::vector<double> values;  // empty while the reply is outstanding
  };
  void connect();
  void take(const ipc::ProbeReply& reply);
  Entry* entry(std::uint64_t seq);
  void lose(const ipc::Error& e, double t);
  bool apply_newest(std::span<double> inputs);
  void say(const std::string& line) const;

  IpcExchangeSettings settings_;
  IpcLayout layout_;
  double interval_ = 0.0;
  bool restart_on_change_ = false;  // the equations read a received input
  std::optional<ipc::Client> client_;
  std::vector<std::size_t> probe_slot_;  // layout probe -> index in the server's PROBE
  std::vector<std::size_t> contact_slot_;  // layout contact pair -> index in the PROBE's contacts
  std::string peer_;
  std::uint64_t seq_ = 0;
  double last_t_ = 0.0;
  std::uint64_t newest_applied_ = 0;
  std::deque<Entry> entries_;  // exchanges not yet forgotten, in seq order
  bool answered_ = false;
  bool lost_ = false;
  bool finished_ = false;
  std::string loss_message_;
};

}  // namespace bondsim::sinks
