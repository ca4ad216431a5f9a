#include "bondsim/multibody/builtins.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>

#include "bondsim/dae/diagnostic.h"
#include "bondsim/multibody/builtins_part_search.h"
#include "geometry/mass/mesh_mass_properties.h"
#include "geometry/meshfile/read_mesh.h"

namespace bondsim::multibody {

namespace fs = std::filesystem;
using graph::BuiltinArg;
using graph::BuiltinContext;
using graph::ConstMatrix;
using geometry::mass_properties;
using geometry::MassProperties;

namespace {

// A model names each link's part three times (volume, centre, inertia) and the IRB
// model sums all seven volumes: keep each file's unit-density properties, keyed by the
// file and its modification time so an edited part is read again.
struct CachedPart {
  fs::file_time_type mtime;
  MassProperties unit_density;  // in mesh units, density 1
};

const MassProperties& part_properties(const fs::path& file) {
  static std::mutex mutex;
  static std::map<fs::path, CachedPart> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  std::error_code ec;
  const fs::file_time_type mtime = fs::last_write_time(file, ec);
  auto it = cache.find(file);
  if (it != cache.end() && !ec && it->second.mtime == mtime) return it->second.unit_density;
  CachedPart entry{mtime, mass_properties(geometry::read_mesh(file), 1.0)};
  return cache.insert_or_assign(file, std::move(entry)).first->second.unit_density;
}

const std::string& part_name(const BuiltinArg& a, const BuiltinContext& ctx, const char* fn) {
  if (!a.is_string)
    throw dae::ModelError(ctx.where, std::string("found a number as the part of ") + fn +
                                         ", expected a part name in quotes");
  return a.text;
}

double scalar_arg(const BuiltinArg& a, const BuiltinContext& ctx, const char* fn, const char* what) {
  if (a.is_string || a.number.values.size() != 1)
    throw dae::ModelError(ctx.where, std::string("found ") + (a.is_string ? "a string" : "a matrix") +
                                         " as the " + what + " of " + fn + ", expected a number");
  return a.number.values[0];
}

double unit_arg(const std::vector<BuiltinArg>& args, std::size_t at, const BuiltinContext& ctx,
                const char* fn) {
  if (args.size() <= at) return 0.001;
  const double u = scalar_arg(args[at], ctx, fn, "mesh unit");
  if (!(std::isfinite(u) && u > 0.0))
    throw dae::ModelError(ctx.where, "found mesh unit " + std::to_string(u) + " in " + fn +
                                         ", expected a length in metres > 0");
  return u;
}

// Finds and measures the part; every failure becomes a model error at the call.
const MassProperties& lookup(const std::string& name, const BuiltinContext& ctx, const char* fn) {
  const char* env = std::getenv("BONDSIM_PARTS");
  const auto folders = model_part_folders(ctx.model_file, ctx.library_path, env ? env : "");
  const auto file = find_model_part(folders, name);
  if (!file) {
    std::vector<std::string> notes;
    for (const auto& f : folders) notes.push_back("searched " + f.string());
    throw dae::ModelError(ctx.where, "found no mesh file for part \"" + name + "\" in " + fn +
                                         ", expected NAME.stl (or .obj/.ply/.off) in a part folder",
                          notes);
  }
  try {
    return part_properties(*file);
  } catch (const std::exception& e) {
    throw dae::ModelError(ctx.where, "found part \"" + name + "\" unusable in " + fn +
                                         ", expected a closed, outward-oriented triangle mesh",
                          {e.what()});
  }
}

ConstMatrix mesh_volume(const std::vector<BuiltinArg>& args, const BuiltinContext& ctx) {
  const auto& p = lookup(part_name(args[0], ctx, "mesh_volume"), ctx, "mesh_volume");
  const double u = unit_arg(args, 1, ctx, "mesh_volume");
  return ConstMatrix::scalar(p.volume * u * u * u);
}

ConstMatrix mesh_com(const std::vector<BuiltinArg>& args, const BuiltinContext& ctx) {
  const auto& p = lookup(part_name(args[0], ctx, "mesh_com"), ctx, "mesh_com");
  const double u = unit_arg(args, 1, ctx, "mesh_com");
  return ConstMatrix{3, 1, {p.com.x() * u, p.com.y() * u, p.com.z() * u}};
}

ConstMatrix mesh_inertia(const std::vector<BuiltinArg>& args, const BuiltinContext& ctx) {
  const auto& p = lookup(part_name(args[0], ctx, "mesh_inertia"), ctx, "mesh_inertia");
  const double mass = scalar_arg(args[1], ctx, "mesh_inertia", "mass");
  if (!(std::isfinite(mass) && mass > 0.0))
    throw dae::ModelError(ctx.where, "found mass " + std::to_string(mass) +
                                         " in mesh_inertia, expected a mass in kg > 0");
  const double u = unit_arg(args, 2, ctx, "mesh_inertia");
  // Unit-density inertia (mesh units^5) scaled to the solid of the given mass: the
  // density is mass / volume; lengths squared scale by u^2.
  const double factor = mass / p.volume * u * u;
  ConstMatrix m{3, 3, {}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.values.push_back(p.inertia_com(r, c) * factor);
  return m;
}

}  // namespace

void register_multibody_builtins(graph::BuiltinRegistry& registry) {
  registry.add({"mesh_volume", 1, 2, "mesh_volume(part [, unit_m])", mesh_volume});
  registry.add({"mesh_com", 1, 2, "mesh_com(part [, unit_m])", mesh_com});
  registry.add({"mesh_inertia", 2, 3, "mesh_inertia(part, mass [, unit_m])", mesh_inertia});
}

}  // namespace bondsim::multibody
