// The trajectory CSV reader on arbitrary text (visual/render/sequence/trajectory_csv.h).
// The first byte gives the scene's joints: its low 3 bits the count (0..7), the next
// ones whether each is prismatic.  Checked beyond "no crash": a failure is a
// TrajectoryCsvError (FILE:LINE:COL: error: ...); a success has one value per joint in
// every row, times non-decreasing and finite, and Trajectory::at() answers at the ends
// and in between.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "visual/render/sequence/trajectory_csv.h"

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_trajectory_csv: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 65536) return 0;
  std::vector<bondsim::visual::JointType> joints;
  for (unsigned k = 0; k < (data[0] & 7u); ++k)
    joints.push_back(((data[0] >> (3 + k % 5)) & 1u) ? bondsim::visual::JointType::Prismatic
                                                      : bondsim::visual::JointType::Revolute);
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  bondsim::visual::Trajectory t;
  try {
    t = bondsim::visual::parse_trajectory_csv(text, "fuzz.csv", joints);
  } catch (const bondsim::visual::TrajectoryCsvError& e) {
    if (std::string(e.what()).rfind("fuzz.csv:", 0) != 0) fail(std::string("error not naming the file: ") + e.what());
    return 0;
  }
  if (t.times_s.size() != t.values.size()) fail("times and rows differ in number");
  for (std::size_t r = 0; r < t.values.size(); ++r) {
    if (t.values[r].size() != joints.size()) fail("a row without one value per joint");
    if (!std::isfinite(t.times_s[r])) fail("a non-finite time");
    if (r > 0 && t.times_s[r] < t.times_s[r - 1]) fail("times decrease");
  }
  if (!t.times_s.empty()) {
    const double a = t.times_s.front(), b = t.end_time();
    for (double at : {a, b, 0.5 * (a + b), a - 1.0, b + 1.0}) {
      if (t.at(at).size() != joints.size()) fail("at() without one value per joint");
    }
  }
  return 0;
}
