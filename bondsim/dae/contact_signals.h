#pragma once
// The received signals of a contact pair that a model's ipc block asks for with
// `receive contact NAME;` (docs/modelling-language.md): the pair's first
// kMaxContactPoints contact points, in the scene's root frame and mm, and how many
// points the visualizer reported.  Each is a received input named NAME + suffix and a
// result column of that name.

#include <array>
#include <cstddef>
#include <string_view>

namespace bondsim::dae {

// The fields of one point, in this order: signed distance, point on A, point on B,
// unit normal (A towards B).
inline constexpr std::size_t kContactPointFields = 10;
// The points received per pair: a contact manifold has at most four.
inline constexpr std::size_t kMaxContactPoints = 4;

// Point 1's fields, the number of points (1 apart, up to a manifold when touching), then
// the fields of points 2, 3 and 4 (NAME_2_d_mm ...; NaN where the pair has fewer points).
inline constexpr std::array<std::string_view, 1 + kMaxContactPoints * kContactPointFields> kContactSignalSuffixes = {
    "_d_mm",   "_ax_mm",   "_ay_mm",   "_az_mm",   "_bx_mm",   "_by_mm",   "_bz_mm",   "_nx",   "_ny",   "_nz",
    "_points",
    "_2_d_mm", "_2_ax_mm", "_2_ay_mm", "_2_az_mm", "_2_bx_mm", "_2_by_mm", "_2_bz_mm", "_2_nx", "_2_ny", "_2_nz",
    "_3_d_mm", "_3_ax_mm", "_3_ay_mm", "_3_az_mm", "_3_bx_mm", "_3_by_mm", "_3_bz_mm", "_3_nx", "_3_ny", "_3_nz",
    "_4_d_mm", "_4_ax_mm", "_4_ay_mm", "_4_az_mm", "_4_bx_mm", "_4_by_mm", "_4_bz_mm", "_4_nx", "_4_ny", "_4_nz"};
inline constexpr std::size_t kContactPointCountSignal = kContactPointFields;

// Which point (0-based) and field signal k of kContactSignalSuffixes carries; not for
// the count signal.
struct ContactField {
  std::size_t point = 0;
  std::size_t field = 0;
};
constexpr ContactField contact_field(std::size_t k) {
  if (k < kContactPointCountSignal) return {0, k};
  const std::size_t rest = k - kContactPointCountSignal - 1;
  return {1 + rest / kContactPointFields, rest % kContactPointFields};
}

}  // namespace bondsim::dae
