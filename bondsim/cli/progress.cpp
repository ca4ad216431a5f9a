#include "bondsim/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace bondsim::cli {

void Progress::begin(const solve::RunHeader& h) {
  start_ = last_ = std::chrono::steady_clock::now();
  t_end_ = h.t_end;
  tty_ = ::isatty(STDERR_FILENO) != 0;
}

void Progress::sample(const solve::Sample& s) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::seconds(1)) return;
  last_ = now;
  print(s.t, false);
}

void Progress::end(solve::RunEnd, double t) {
  if (printed_) print(t, true);
}

void Progress::print(double t, bool final) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double pct = t_end_ > 0 ? 100.0 * t / t_end_ : 100.0;
  std::fprintf(stderr, "%sbondsim: t = %.6g / %.6g s (%.0f%%), wall %.1f s%s", tty_ ? "\r" : "",
               t, t_end_, pct, wall, tty_ && !final ? "" : "\n");
  std::fflush(stderr);
  printed_ = true;
}

}  // namespace bondsim::cli
