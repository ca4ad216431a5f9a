#include "bondsim/plot/axis_label.h"

#include <map>

namespace bondsim::plot {

ColumnLabel label_of(const std::string& column) {
  // Suffix -> unit as printed.  Compound units are written without separators in
  // column names (mps = m/s, radps = rad/s, Nm = N m).
  static const std::map<std::string, std::string> units = {
      {"s", "s"},         {"ms", "ms"},       {"m", "m"},         {"mm", "mm"},
      {"cm", "cm"},       {"km", "km"},       {"rad", "rad"},     {"deg", "deg"},
      {"mps", "m/s"},     {"mmps", "mm/s"},   {"mps2", "m/s^2"},  {"radps", "rad/s"},
      {"radps2", "rad/s^2"}, {"degps", "deg/s"}, {"N", "N"},      {"kN", "kN"},
      {"Nm", "N m"},      {"Ns", "N s"},      {"Nms", "N m s"},   {"kg", "kg"},
      {"kgm2", "kg m^2"}, {"J", "J"},         {"W", "W"},         {"kW", "kW"},
      {"V", "V"},         {"A", "A"},         {"Ohm", "Ohm"},     {"Pa", "Pa"},
      {"bar", "bar"},     {"Hz", "Hz"},       {"K", "K"},         {"C", "C"},
      {"m3", "m^3"},      {"m3ps", "m^3/s"},  {"rpm", "rpm"},     {"1", "1"},
  };
  const std::size_t us = column.rfind('_');
  if (us == std::string::npos || us == 0 || us + 1 == column.size()) return {column, ""};
  const auto it = units.find(column.substr(us + 1));
  if (it == units.end()) return {column, ""};
  return {column.substr(0, us), it->second};
}

}  // namespace bondsim::plot
