#include "bondsim/sinks/received_columns.h"

#include <limits>

namespace bondsim::sinks {

ReceivedColumns::ReceivedColumns(solve::Observer& downstream, std::vector<std::size_t> columns,
                                 IpcExchange* exchange)
    : downstream_(downstream), columns_(std::move(columns)), exchange_(exchange) {}

std::vector<std::size_t> ReceivedColumns::columns_of(const dae::IndexOneDae& model) {
  std::vector<std::size_t> out;
  if (!model.ipc) return out;
  for (std::uint32_t input : model.ipc->receives) {
    const std::string& name = model.inputs[input].name;
    for (std::size_t c = 0; c < model.outputs.size(); ++c)
      if (model.outputs[c].column == name) out.push_back(c);
  }
  return out;
}

void ReceivedColumns::begin(const solve::RunHeader& header) { downstream_.begin(header); }

void ReceivedColumns::event(double t, const std::string& what) { downstream_.event(t, what); }

void ReceivedColumns::release(Row& row, const double* values) {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    row.outputs[columns_[i]] = values ? values[i] : std::numeric_limits<double>::quiet_NaN();
  solve::Sample s;
  s.t = row.t;
  s.outputs = row.outputs;
  downstream_.sample(s);
}

void ReceivedColumns::release_ready() {
  while (!held_.empty()) {
    Row& row = held_.front();
    const double* values = exchange_ && row.seq > 0 ? exchange_->values_of(row.seq) : nullptr;
    if (values == nullptr && exchange_ && row.seq > 0) return;  // its reply is still on the way
    release(row, values);
    if (exchange_) exchange_->forget_before(row.seq);
    spare_.push_back(std::move(row));
    held_.pop_front();
  }
}

void ReceivedColumns::sample(const solve::Sample& s) {
  Row row;
  if (!spare_.empty()) {
    row = std::move(spare_.back());
    spare_.pop_back();
  }
  row.t = s.t;
  row.seq = exchange_ ? exchange_->last_seq() : 0;
  row.outputs.assign(s.outputs.begin(), s.outputs.end());
  held_.push_back(std::move(row));
  if (held_.size() > max_held_) max_held_ = held_.size();
  release_ready();
}

void ReceivedColumns::end(solve::RunEnd how, double t_reached) {
  if (ended_) return;
  ended_ = true;
  if (exchange_) exchange_->finish();  // the last replies arrive (or are NaN: lost)
  release_ready();
  while (!held_.empty()) {  // only if finishing failed without marking them: NaN
    release(held_.front(), nullptr);
    held_.pop_front();
  }
  downstream_.end(how, t_reached);
}

}  // namespace bondsim::sinks
