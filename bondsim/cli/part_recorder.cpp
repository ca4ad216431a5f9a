#include "bondsim/cli/part_recorder.h"

#include <cstdlib>

#include "bondsim/multibody/builtins_part_search.h"

namespace bondsim::cli {

namespace {
constexpr const char* kPartBuiltins[] = {"mesh_volume", "mesh_com", "mesh_inertia"};
}  // namespace

PartRecorder::PartRecorder() {
  auto& registry = graph::builtin_registry();
  for (const char* name : kPartBuiltins) {
    const graph::Builtin* b = registry.find(name);
    if (!b) continue;
    saved_.push_back(*b);
    graph::Builtin wrapped = *b;
    wrapped.fn = [this, inner = b->fn](const std::vector<graph::BuiltinArg>& args, const graph::BuiltinContext& ctx) {
      if (!args.empty() && args[0].is_string) {
        // The search of the builtins themselves (builtins_part_search.h).
        const char* env = std::getenv("BONDSIM_PARTS");
        const auto folders = multibody::model_part_folders(ctx.model_file, ctx.library_path, env ? env : "");
        if (auto file = multibody::find_model_part(folders, args[0].text)) files_.insert(std::filesystem::canonical(*file));
      }
      return inner(args, ctx);
    };
    registry.add(std::move(wrapped));
  }
}

PartRecorder::~PartRecorder() {
  for (auto& b : saved_) graph::builtin_registry().add(std::move(b));
}

}  // namespace bondsim::cli
