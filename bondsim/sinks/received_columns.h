#pragma once
// The received signals' result columns, each row with the reply to its own exchange.
// Sits between the solver and the results sink (CSV): a row whose exchange has not been
// answered yet (streaming mode) is held, in order, until the reply arrives, then passed
// on with the received columns set from that reply; a row after an exchange interval's
// start shows that exchange's reply (the value the model's input holds there).  In
// lock-step mode every reply is there before its row, so no row waits.
//
// Without a visualizer (a run without --visual) and for exchanges the visualizer never
// answered (it was lost), the received columns are NaN: the CSV always has the same
// columns, and a number in them is always a value that came back.  The model's
// equations meanwhile see the received inputs' declared initial (or last received)
// values.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "bondsim/sinks/ipc_exchange.h"
#include "bondsim/solve/observer.h"

namespace bondsim::sinks {

class ReceivedColumns : public solve::Observer {
 public:
  // `columns`: where each received signal (in the model's receive order) is among the
  // run's output columns.  `exchange` may be null (no visualizer: NaN).
  ReceivedColumns(solve::Observer& downstream, std::vector<std::size_t> columns, IpcExchange* exchange);

  bool needs_state() const override { return false; }
  void begin(const solve::RunHeader& header) override;
  void sample(const solve::Sample& s) override;
  void event(double t, const std::string& what) override;
  // Ends the visualizer's session (IpcExchange::finish), passes every held row on (NaN
  // where no reply came) and ends the sink.
  void end(solve::RunEnd how, double t_reached) override;

  std::size_t held() const { return held_.size(); }
  std::size_t max_held() const { return max_held_; }

  // The received columns' positions for a model (by column name = receive name).
  static std::vector<std::size_t> columns_of(const dae::IndexOneDae& model);

 private:
  struct Row {
    double t = 0.0;
    std::uint64_t seq = 0;
    std::vector<double> outputs;
  };
  void release(Row& row, const double* values);
  void release_ready();

  solve::Observer& downstream_;
  std::vector<std::size_t> columns_;
  IpcExchange* exchange_;
  std::deque<Row> held_;
  std::vector<Row> spare_;  // rows released, their buffers reused
  std::size_t max_held_ = 0;
  bool ended_ = false;
};

}  // namespace bondsim::sinks
