#pragma once
// Axis labels from result column names, whose unit is the last part of the name
// (`tip_x_mm` -> "tip_x [mm]", `tau1_Nm` -> "tau1 [N m]", `t_s` -> "t [s]").

#include <string>

namespace bondsim::plot {

struct ColumnLabel {
  std::string quantity;  // "tip_x"
  std::string unit;      // "mm"; empty if the name carries no known unit
  std::string text() const { return unit.empty() ? quantity : quantity + " [" + unit + "]"; }
};

ColumnLabel label_of(const std::string& column);

}  // namespace bondsim::plot
