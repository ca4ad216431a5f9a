#include "bondsim/fmi/column_units.h"

#include <map>

namespace bondsim::fmi {

std::optional<FmiUnit> column_unit(const std::string& column) {
  // Compound units are written without separators in column names (mps = m/s,
  // radps = rad/s, Nm = N m).
  static const std::map<std::string, FmiUnit> units = {
      {"s", {"s", 0, 0, 1, 0, 0, 0, 1.0}},
      {"ms", {"ms", 0, 0, 1, 0, 0, 0, 1e-3}},
      {"m", {"m", 0, 1, 0, 0, 0, 0, 1.0}},
      {"mm", {"mm", 0, 1, 0, 0, 0, 0, 1e-3}},
      {"cm", {"cm", 0, 1, 0, 0, 0, 0, 1e-2}},
      {"km", {"km", 0, 1, 0, 0, 0, 0, 1e3}},
      {"rad", {"rad", 0, 0, 0, 0, 0, 1, 1.0}},
      {"deg", {"deg", 0, 0, 0, 0, 0, 1, 0.017453292519943295}},
      {"mps", {"m/s", 0, 1, -1, 0, 0, 0, 1.0}},
      {"mmps", {"mm/s", 0, 1, -1, 0, 0, 0, 1e-3}},
      {"mps2", {"m/s2", 0, 1, -2, 0, 0, 0, 1.0}},
      {"radps", {"rad/s", 0, 0, -1, 0, 0, 1, 1.0}},
      {"radps2", {"rad/s2", 0, 0, -2, 0, 0, 1, 1.0}},
      {"degps", {"deg/s", 0, 0, -1, 0, 0, 1, 0.017453292519943295}},
      {"rpm", {"rev/min", 0, 0, -1, 0, 0, 1, 0.10471975511965977}},
      {"Hz", {"Hz", 0, 0, -1, 0, 0, 0, 1.0}},
      {"N", {"N", 1, 1, -2, 0, 0, 0, 1.0}},
      {"kN", {"kN", 1, 1, -2, 0, 0, 0, 1e3}},
      {"Nm", {"N.m", 1, 2, -2, 0, 0, 0, 1.0}},
      {"Ns", {"N.s", 1, 1, -1, 0, 0, 0, 1.0}},
      {"Nms", {"N.m.s", 1, 2, -1, 0, 0, 0, 1.0}},
      {"kg", {"kg", 1, 0, 0, 0, 0, 0, 1.0}},
      {"kgm2", {"kg.m2", 1, 2, 0, 0, 0, 0, 1.0}},
      {"J", {"J", 1, 2, -2, 0, 0, 0, 1.0}},
      {"W", {"W", 1, 2, -3, 0, 0, 0, 1.0}},
      {"kW", {"kW", 1, 2, -3, 0, 0, 0, 1e3}},
      {"V", {"V", 1, 2, -3, -1, 0, 0, 1.0}},
      {"A", {"A", 0, 0, 0, 1, 0, 0, 1.0}},
      {"Ohm", {"Ohm", 1, 2, -3, -2, 0, 0, 1.0}},
      {"Pa", {"Pa", 1, -1, -2, 0, 0, 0, 1.0}},
      {"bar", {"bar", 1, -1, -2, 0, 0, 0, 1e5}},
      {"K", {"K", 0, 0, 0, 0, 1, 0, 1.0}},
      {"m3", {"m3", 0, 3, 0, 0, 0, 0, 1.0}},
      {"m3ps", {"m3/s", 0, 3, -1, 0, 0, 0, 1.0}},
  };
  const std::size_t us = column.rfind('_');
  if (us == std::string::npos || us == 0 || us + 1 == column.size()) return std::nullopt;
  const auto it = units.find(column.substr(us + 1));
  if (it == units.end()) return std::nullopt;
  return it->second;
}

}  // namespace bondsim::fmi
