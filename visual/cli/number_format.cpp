#include "visual/cli/number_format.h"

#include <cstdio>

namespace bondsim::visual::cli {

namespace {
// A tiny negative value prints as "-0.000000000": the sign of zero is noise.
std::string without_negative_zero(std::string s) {
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}
}  // namespace

std::string fixed9(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9f", v);
  return without_negative_zero(buf);
}

std::string short_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return without_negative_zero(buf);
}

}  // namespace bondsim::visual::cli
