// The scene script on arbitrary text: parse and build the scene (docs/scene-language.md),
// as `bondsim-visual check` does, with the project's parts (models/parts) findable.
// A bad script must end in a SourceError (FILE:LINE:COL: error: ...) or another
// std::runtime_error with a message; a std::logic_error or bad_alloc escaping is a bug
// of ours and is reported as a crash.  Inputs above kMaxBytes are skipped.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

#include "diagnostics/source_error.h"
#include "visual/script/build_scene.h"
#include "visual/script/parser.h"

namespace {
constexpr std::size_t kMaxBytes = 8192;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxBytes) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  bondsim::visual::BuildOptions options;
  options.part_dirs = {BONDSIM_SOURCE_DIR "/models/parts"};
  options.env_parts = "";
  try {
    const bondsim::visual::Scene scene =
        bondsim::visual::build_scene(bondsim::visual::parse_script_text(text, "fuzz.scn"), options);
    (void)scene;
  } catch (const std::logic_error& e) {
    std::fprintf(stderr, "fuzz_scene_script: std::logic_error escaped: %s\n", e.what());
    std::abort();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fuzz_scene_script: bad_alloc escaped\n");
    std::abort();
  } catch (const std::runtime_error& e) {
    if (e.what()[0] == '\0') {
      std::fprintf(stderr, "fuzz_scene_script: an error without a message\n");
      std::abort();
    }
  }
  return 0;
}
