#include "bondsim/sinks/ipc_exchange.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "bondsim/dae/contact_signals.h"
#include "ipc/protocol/error.h"

namespace bondsim::sinks {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", t);
  return b;
}

using Clock = std::chrono::steady_clock;

// Signal k of contact_signals.h from a pair's points (the client checked there is at
// least one); NaN for a point beyond those the pair has.
double contact_signal_value(const ipc::PairContacts& pair, int k) {
  if (static_cast<std::size_t>(k) == dae::kContactPointCountSignal) return static_cast<double>(pair.size());
  const dae::ContactField f = dae::contact_field(static_cast<std::size_t>(k));
  if (f.point >= pair.size()) return kNaN;
  const ipc::ContactPoint& c = pair[f.point];
  const ipc::Point3* points[] = {&c.on_a, &c.on_b, &c.normal};
  if (f.field == 0) return c.distance;
  const ipc::Point3& p = *points[(f.field - 1) / 3];
  const std::size_t axis = (f.field - 1) % 3;
  return axis == 0 ? p.x : (axis == 1 ? p.y : p.z);
}

}  // namespace

IpcExchange::IpcExchange(const dae::IndexOneDae& model, IpcExchangeSettings settings)
    : settings_(std::move(settings)), layout_(ipc_layout(model)) {
  const double spec = model.ipc->interval;
  const double dt = settings_.output_interval;
  interval_ = (spec > 0.0 && !(dt > 0.0 && std::fabs(spec - dt) <= 1e-9 * dt)) ? spec : 0.0;
  const std::vector<bool> read = inputs_read_by_equations(model);
  for (const auto& r : layout_.receives) restart_on_change_ = restart_on_change_ || read[r.input];
  connect();
}

IpcExchange::~IpcExchange() = default;

void IpcExchange::say(const std::string& line) const {
  if (settings_.report)
    settings_.report(line);
  else
    std::cerr << line << std::endl;
}

void IpcExchange::connect() {
  ipc::ClientOptions options;
  options.signals = layout_.signals;
  options.probes = layout_.probes;
  options.contacts = layout_.contacts;
  options.reply_timeout = settings_.reply_timeout;
  options.window = settings_.window;
  options.software = "bondsim (" + std::string(settings_.mode == ExchangeMode::LockStep ? "lock-step" : "streaming") + ")";
  if (!settings_.peer_alive) {
    options.connect_timeout = settings_.connect_timeout;
    client_.emplace(ipc::Client::connect(settings_.endpoint, options));
  } else {
    // A visualizer we started is watched while it gets ready: connect in short slices.
    const Clock::time_point deadline = Clock::now() + settings_.connect_timeout;
    options.connect_timeout = std::chrono::milliseconds(250);
    for (;;) {
      try {
        client_.emplace(ipc::Client::connect(settings_.endpoint, options));
        break;
      } catch (const ipc::Error& e) {
        if (e.kind() != ipc::Error::Kind::ConnectFailed) throw;
        if (!settings_.peer_alive())
          throw ipc::Error(ipc::Error::Kind::ConnectFailed,
                           "the visualizer exited before it served " + settings_.endpoint.text());
        if (Clock::now() >= deadline)
          throw ipc::Error(ipc::Error::Kind::ConnectFailed,
                           "the visualizer did not serve " + settings_.endpoint.text() + " within " +
                               std::to_string(settings_.connect_timeout.count() / 1000) + " s: " + e.what());
      }
    }
  }
  for (const std::string& p : layout_.probes) probe_slot_.push_back(client_->probe_index(p));
  for (const std::string& c : layout_.contacts) contact_slot_.push_back(client_->contact_index(c));
  peer_ = client_->peer();
}

double IpcExchange::interval() const { return interval_; }

IpcExchange::Entry* IpcExchange::entry(std::uint64_t seq) {
  if (entries_.empty() || seq < entries_.front().seq || seq > entries_.back().seq) return nullptr;
  return &entries_[static_cast<std::size_t>(seq - entries_.front().seq)];
}

const double* IpcExchange::values_of(std::uint64_t seq) const {
  if (entries_.empty() || seq < entries_.front().seq || seq > entries_.back().seq) return nullptr;
  const Entry& e = entries_[static_cast<std::size_t>(seq - entries_.front().seq)];
  return e.values.empty() ? nullptr : e.values.data();
}

void IpcExchange::forget_before(std::uint64_t seq) {
  while (!entries_.empty() && entries_.front().seq < seq) entries_.pop_front();
}

void IpcExchange::take(const ipc::ProbeReply& reply) {
  Entry* e = entry(reply.seq);
  if (e == nullptr) return;  // cannot happen: entries are forgotten only once answered
  e->values.resize(layout_.receives.size());
  for (std::size_t i = 0; i < layout_.receives.size(); ++i) {
    const IpcLayout::Receive& r = layout_.receives[i];
    if (r.contact) {
      e->values[i] = contact_signal_value(reply.contacts[contact_slot_[r.probe]], r.axis);
      continue;
    }
    const ipc::Point3& p = reply.points[probe_slot_[r.probe]];
    e->values[i] = r.axis == 0 ? p.x : (r.axis == 1 ? p.y : p.z);
  }
}

bool IpcExchange::apply_newest(std::span<double> inputs) {
  for (auto it = entries_.rbegin(); it != entries_.rend() && it->seq > newest_applied_; ++it) {
    if (it->values.empty()) continue;
    newest_applied_ = it->seq;
    bool changed = false;
    for (std::size_t i = 0; i < layout_.receives.size(); ++i) {
      double& in = inputs[layout_.receives[i].input];
      // NaN (a contact point the pair does not have) stays NaN: no change.
      const double v = it->values[i];
      if (in != v && !(std::isnan(in) && std::isnan(v))) changed = true;
      in = v;
    }
    return changed && restart_on_change_;
  }
  return false;
}

bool IpcExchange::exchange(double t, std::span<const double> sends, std::span<double> inputs) {
  const std::uint64_t seq = ++seq_;
  last_t_ = t;
  entries_.push_back(Entry{seq, {}});
  answered_ = false;
  if (lost_) {
    entries_.back().values.assign(layout_.receives.size(), kNaN);
    return false;  // the inputs keep their last received values
  }
  try {
    if (settings_.mode == ExchangeMode::LockStep) {
      take(client_->exchange(seq, t, sends));
    } else {
      client_->send_state(seq, t, sends);
      for (const ipc::ProbeReply& r : client_->poll_replies()) take(r);
    }
  } catch (const ipc::Error& e) {
    lose(e, t);
    if (settings_.on_loss == OnVisualLoss::Stop) throw VisualLost(t, loss_message_);
    say("bondsim: warning: " + loss_message_ + "; continuing without it (received columns are NaN from t = " +
        seconds(t) + " s)");
    return false;
  }
  const std::uint64_t applied = newest_applied_;
  const bool changed = apply_newest(inputs);
  answered_ = newest_applied_ != applied;
  return changed;
}

void IpcExchange::lose(const ipc::Error& e, double t) {
  lost_ = true;
  loss_message_ = "lost the visualizer at t = " + seconds(t) + " s: " + e.what();
  for (Entry& entry : entries_)
    if (entry.values.empty()) entry.values.assign(layout_.receives.size(), kNaN);
  client_.reset();  // closes our ends (a failed client says nothing more)
}

void IpcExchange::finish() {
  if (finished_) return;
  finished_ = true;
  if (lost_ || !client_) return;
  try {
    if (settings_.mode == ExchangeMode::Streaming)
      for (const ipc::ProbeReply& r : client_->wait_replies()) take(r);
    client_->bye();
    for (const ipc::ProbeReply& r : client_->poll_replies()) take(r);
    client_.reset();
  } catch (const ipc::Error& e) {
    lose(e, last_t_);
    say("bondsim: warning: at the end of the run: " + loss_message_);
  }
}

}  // namespace bondsim::sinks
