#pragma once
// The received signals of a contact pair that a model's ipc block asks for with
// `receive contact NAME;` (docs/modelling-language.md): the pair's first contact point,
// in the scene's root frame and mm, and how many points the visualizer reported.  Each
// is a received input named NAME + suffix and a result column of that name.

#include <array>
#include <cstddef>
#include <string_view>

namespace bondsim::dae {

// In this order: signed distance, point on A, point on B, unit normal (A towards B),
// the number of points (1 apart, up to a manifold when touching).
inline constexpr std::array<std::string_view, 11> kContactSignalSuffixes = {
    "_d_mm", "_ax_mm", "_ay_mm", "_az_mm", "_bx_mm", "_by_mm", "_bz_mm", "_nx", "_ny", "_nz", "_points"};
inline constexpr std::size_t kContactPointCountSignal = 10;

}  // namespace bondsim::dae
