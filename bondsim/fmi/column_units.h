#pragma once
// The unit of a result column from its name's last part (`tip_x_mm` -> mm, `tau1_Nm` ->
// N.m, `v_mps` -> m/s), as an FMI 2.0 unit: a name and its exponents of the SI base
// units with a factor (modelDescription.xml's UnitDefinitions).  The suffixes are those
// `bondsim plot` labels its axes with (bondsim/plot/axis_label.cpp).

#include <optional>
#include <string>

namespace bondsim::fmi {

struct FmiUnit {
  std::string name;  // "m/s", "N.m"
  // Exponents of kg, m, s, A, K, rad, and the factor to SI (mm: 0.001).
  int kg = 0, m = 0, s = 0, A = 0, K = 0, rad = 0;
  double factor = 1.0;
};

std::optional<FmiUnit> column_unit(const std::string& column);

}  // namespace bondsim::fmi
