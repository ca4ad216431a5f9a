#include "bondsim/cli/sweep_plan.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace bondsim::cli {

namespace {

double number(const std::string& s, const std::string& set) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
    throw std::runtime_error("--set " + set + ": found '" + s + "', expected a finite number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = s.find(sep, begin);
    out.push_back(s.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return out;
    begin = end + 1;
  }
}

}  // namespace

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string shell_quote(const std::string& arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                           "0123456789_-+=.,:/@%") == std::string::npos;
  if (plain) return arg;
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

SweepAxis parse_sweep_axis(const std::string& set) {
  const std::size_t eq = set.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::runtime_error("--set '" + set + "', expected path=LO:HI:N, path=A,B,C or path=VALUE");
  SweepAxis a;
  a.path = set.substr(0, eq);
  const std::string rhs = set.substr(eq + 1);
  if (rhs.find(':') != std::string::npos) {
    const std::vector<std::string> p = split(rhs, ':');
    if (p.size() != 3) throw std::runtime_error("--set " + set + ": found a range without 3 parts, expected LO:HI:N");
    const double lo = number(p[0], set), hi = number(p[1], set), n = number(p[2], set);
    if (n != std::floor(n) || n < 1 || n > 1e6)
      throw std::runtime_error("--set " + set + ": found N = " + p[2] + ", expected a count from 1 to 1000000");
    const auto count = static_cast<std::size_t>(n);
    for (std::size_t j = 0; j < count; ++j)
      a.values.push_back(count == 1 ? lo
                                    : j + 1 == count ? hi
                                                     : lo + (hi - lo) * static_cast<double>(j) / static_cast<double>(count - 1));
  } else {
    for (const std::string& v : split(rhs, ',')) a.values.push_back(number(v, set));
  }
  return a;
}

std::vector<SweepRun> plan_sweep(const std::vector<SweepAxis>& axes, const std::vector<std::string>& base,
                                 const std::string& out_dir) {
  std::size_t total = 1;
  for (const SweepAxis& a : axes) total *= a.values.size();
  std::vector<SweepRun> runs;
  for (std::size_t k = 0; k < total; ++k) {
    SweepRun r;
    r.argv = base;
    std::size_t rest = k;
    std::vector<std::size_t> index(axes.size());
    for (std::size_t j = axes.size(); j-- > 0;) {  // the last axis varies fastest
      index[j] = rest % axes[j].values.size();
      rest /= axes[j].values.size();
    }
    for (std::size_t j = 0; j < axes.size(); ++j) {
      const double v = axes[j].values[index[j]];
      r.values.push_back(v);
      r.argv.push_back("--set");
      r.argv.push_back(axes[j].path + "=" + number_text(v));
    }
    char name[32];
    std::snprintf(name, sizeof name, "run_%04zu.csv", k + 1);
    r.csv = name;
    r.argv.push_back("--out");
    r.argv.push_back((std::filesystem::path(out_dir) / r.csv).string());
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace bondsim::cli
