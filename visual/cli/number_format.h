#pragma once
// How the program prints numbers.  Both are locale-independent (snprintf in the "C"
// locale the program never leaves) and never print "-0".

#include <string>

namespace bondsim::visual::cli {

// "%.9f": probe coordinates.  Fixed point with 1e-9 mm resolution, the accuracy the
// kinematics is tested to, in stable columns without exponents; for a robot within
// 1e4 mm that is 13 significant digits, more than a double's error after the chain of
// transforms carries (about 1e-12 mm).  %.17g would round-trip every bit but prints
// the rounding noise (6.1232339957367574e-14 for a zero).
std::string fixed9(double v);

// "%.6g": sizes, angles and colours in `check`'s summary, as a person reads them.
std::string short_number(double v);

}  // namespace bondsim::visual::cli
