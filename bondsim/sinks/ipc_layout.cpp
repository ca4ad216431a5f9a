#include "bondsim/sinks/ipc_layout.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "bondsim/dae/contact_signals.h"

#include "diagnostics/source_error.h"

namespace bondsim::sinks {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// (pair index, signal index) when `name` is a signal of one of the contact pairs.
std::optional<std::pair<std::size_t, int>> contact_signal(const std::string& name,
                                                          const std::vector<std::string>& contacts) {
  for (std::size_t p = 0; p < contacts.size(); ++p) {
    for (std::size_t k = 0; k < dae::kContactSignalSuffixes.size(); ++k) {
      const std::string_view suffix = dae::kContactSignalSuffixes[k];
      if (name.size() == contacts[p].size() + suffix.size() && name.starts_with(contacts[p]) &&
          ends_with(name, std::string(suffix)))
        return std::pair{p, static_cast<int>(k)};
    }
  }
  return std::nullopt;
}

}  // namespace

IpcLayout ipc_layout(const dae::IndexOneDae& model) {
  const dae::IpcSpec& spec = *model.ipc;
  IpcLayout out;
  for (const auto& send : spec.sends) {
    const std::size_t cut = send.name.rfind('_');
    if (cut == std::string::npos || cut == 0 || cut + 1 == send.name.size())
      throw SourceError(spec.where, "found send '" + send.name +
                                            "' without a unit suffix, expected NAME_UNIT such as q1_rad (revolute) "
                                            "or x1_mm (prismatic)");
    out.signals.push_back({send.name, send.name.substr(cut + 1)});
  }
  out.contacts = spec.contacts;
  static const char* const kAxes[] = {"_x_mm", "_y_mm", "_z_mm"};
  for (std::uint32_t input : spec.receives) {
    const dae::Input& in = model.inputs[input];
    if (auto c = contact_signal(in.name, spec.contacts)) {
      out.receives.push_back({input, c->first, c->second, true});
      continue;
    }
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (ends_with(in.name, kAxes[a]) && in.name.size() > 5) axis = a;
    if (axis < 0)
      throw SourceError(in.where, "found received '" + in.name +
                                          "', expected PROBE_x_mm, PROBE_y_mm or PROBE_z_mm (a probe's coordinate "
                                          "in mm, e.g. Point1_x_mm)");
    const std::string probe = in.name.substr(0, in.name.size() - 5);
    const auto it = std::find(out.probes.begin(), out.probes.end(), probe);
    const std::size_t index = static_cast<std::size_t>(it - out.probes.begin());
    if (it == out.probes.end()) out.probes.push_back(probe);
    out.receives.push_back({input, index, axis});
  }
  return out;
}

std::vector<bool> inputs_read_by_equations(const dae::IndexOneDae& model) {
  std::vector<bool> read(model.inputs.size(), false);
  std::vector<bool> seen(model.pool.size(), false);
  std::vector<dae::ExprId> stack;
  auto walk = [&](dae::ExprId root) {
    stack.push_back(root);
    while (!stack.empty()) {
      const dae::ExprId id = stack.back();
      stack.pop_back();
      if (seen[id]) continue;
      seen[id] = true;
      const dae::Node& n = model.pool.node(id);
      if (n.op == dae::Op::Input) {
        if (n.a < read.size()) read[n.a] = true;
        continue;
      }
      const int k = dae::arity(n.op);
      if (k >= 1) stack.push_back(n.a);
      if (k >= 2) stack.push_back(n.b);
      if (k >= 3) stack.push_back(n.c);
    }
  };
  for (const auto& e : model.equations) walk(e.residual);
  for (const auto& c : model.constraints) walk(c.residual);
  return read;
}

}  // namespace bondsim::sinks
