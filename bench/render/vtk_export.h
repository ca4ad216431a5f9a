#pragma once
// Writes the benchmark's scene for the VTK baseline (vtk_baseline.py), so that VTK
// renders exactly what bondsim's renderer renders: each drawn body's triangles in its
// own frame as a binary STL (the meshes as the script built them from the same part
// files), the per-frame body matrices, the camera and the image settings.
//   DIR/scene.json   {width, height, samples, background, camera{...}, bodies[{stl, color}], frames}
//   DIR/poses.f64    frames x bodies x 16 doubles, row-major 4x4, viewer frame
//   DIR/body_K.stl

#include <filesystem>
#include <span>

#include "visual/render/camera.h"
#include "visual/render/render_options.h"
#include "visual/render/sequence/frame_sequence.h"
#include "visual/scene/scene.h"

namespace bondsim::bench {

void export_for_vtk(const std::filesystem::path& dir, const visual::Scene& scene,
                    std::span<const visual::BodyPoses> frames, const visual::Camera& camera,
                    const visual::RenderOptions& options);

}  // namespace bondsim::bench
