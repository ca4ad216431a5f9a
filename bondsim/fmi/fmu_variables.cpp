#include "bondsim/fmi/fmu_variables.h"

#include <charconv>
#include <cstdio>
#include <map>

#include "diagnostics/source_error.h"

namespace bondsim::fmi {

namespace {

// System::parameters holds "path = value" lines with values printed to full precision
// (%.17g); a scalar parameter's value reads back whole as one number, vectors, matrices
// and strings do not, and FMI has real scalars only.
bool scalar_parameter(const std::string& line, std::string& path, double& value) {
  const auto eq = line.find(" = ");
  if (eq == std::string::npos || eq == 0) return false;
  const char* b = line.data() + eq + 3;
  const char* e = line.data() + line.size();
  const auto r = std::from_chars(b, e, value);
  if (r.ec != std::errc() || r.ptr != e) return false;
  path = line.substr(0, eq);
  return true;
}

std::uint64_t fnv1a(const std::string& text, std::uint64_t hash) {
  for (char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace

const char* causality_name(Causality c) {
  switch (c) {
    case Causality::Output: return "output";
    case Causality::Input: return "input";
    case Causality::Parameter: return "parameter";
  }
  return "?";
}

std::vector<FmuVariable> fmu_variables(const dae::System& system) {
  std::vector<FmuVariable> vars;
  for (std::size_t i = 0; i < system.outputs.size(); ++i) {
    const auto& o = system.outputs[i];
    // Received signals are result columns of a run with a visualizer; an FMU has none.
    bool received = false;
    if (system.ipc)
      for (std::uint32_t r : system.ipc->receives) received = received || system.inputs[r].name == o.column;
    if (received) continue;
    vars.push_back({o.column, Causality::Output, static_cast<std::uint32_t>(i), 0.0, o.where});
  }
  for (std::size_t i = 0; i < system.inputs.size(); ++i) {
    const auto& in = system.inputs[i];
    if (in.external) vars.push_back({in.name, Causality::Input, static_cast<std::uint32_t>(i), in.initial, in.where});
  }
  for (const auto& line : system.parameters) {
    std::string path;
    double value = 0.0;
    if (scalar_parameter(line, path, value)) vars.push_back({path, Causality::Parameter, 0, value, {}});
  }
  std::map<std::string, const FmuVariable*> seen;
  for (const auto& v : vars) {
    auto [it, fresh] = seen.emplace(v.name, &v);
    if (!fresh) {
      const FmuVariable& first = *it->second;
      throw SourceError(v.where.file.empty() ? first.where : v.where,
                        "found " + std::string(causality_name(v.causality)) + " " + v.name + " named as the " +
                            causality_name(first.causality) + " " + first.name +
                            ", expected unique names for the FMU's variables");
    }
  }
  return vars;
}

std::string fmu_guid(const std::string& model_name, const std::vector<FmuVariable>& variables) {
  std::string text = model_name;
  for (const auto& v : variables) text += "\n" + v.name + " " + causality_name(v.causality);
  const std::uint64_t a = fnv1a(text, 0xcbf29ce484222325ull);
  const std::uint64_t b = fnv1a(text, a ^ 0x9e3779b97f4a7c15ull);
  char buf[48];
  std::snprintf(buf, sizeof buf, "{%08llx-%04llx-%04llx-%04llx-%012llx}",
                static_cast<unsigned long long>(a >> 32), static_cast<unsigned long long>((a >> 16) & 0xffff),
                static_cast<unsigned long long>(a & 0xffff), static_cast<unsigned long long>(b >> 48),
                static_cast<unsigned long long>(b & 0xffffffffffffull));
  return buf;
}

}  // namespace bondsim::fmi
