// The model language on arbitrary text: parse, elaborate (bond graph -> equations) and
// analyse (alias elimination, index reduction, compilation), as `bondsim check` does.
// The text stands for a file in models/, so `import` finds the shipped library.
//
// Limits: inputs above kMaxBytes are skipped (a model of that size is no longer a
// parser test, and analysis time grows with it); a model whose elaborated system has
// more than kMaxAnalysedEquations equations is parsed and elaborated but not analysed:
// analysis time grows faster than the system, and mutants of the four shipped models
// above that size (219 to 282 equations: the IRB 1600, the tilting deck, the two
// contact-corner models) dominated a campaign's time, up to 3.8 s an execution in this
// build.  The same stages (aliases, index reduction of the multibody library, contact
// events) run on the double pendulum, the falling box and the bead on a rod (102 to
// 120 equations).  A run of libFuzzer with -timeout=10 reports any input that takes
// longer as a hang.  A model that is wrong must end in a
// SourceError (FILE:LINE:COL: error: ...) or another std::runtime_error with a
// message; a std::logic_error (out_of_range, invalid_argument, length_error) or
// bad_alloc escaping is a bug of ours, not of the model, and is reported as a crash.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/graph/load_model.h"
#include "diagnostics/source_error.h"

namespace {
constexpr std::size_t kMaxBytes = 16384;
constexpr std::size_t kMaxAnalysedEquations = 128;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxBytes) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bondsim::graph::LoadedModel loaded =
        bondsim::graph::load_model_text(text, BONDSIM_SOURCE_DIR "/models/fuzz_input.bgm", {});
    if (loaded.system.eqs.size() > kMaxAnalysedEquations) return 0;
    const bondsim::dae::CompiledDae model(bondsim::dae::analyse(loaded.system));
    (void)model;
  } catch (const std::logic_error& e) {
    std::fprintf(stderr, "fuzz_model_language: std::logic_error escaped: %s\n", e.what());
    std::abort();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fuzz_model_language: bad_alloc escaped\n");
    std::abort();
  } catch (const std::runtime_error& e) {
    if (e.what()[0] == '\0') {
      std::fprintf(stderr, "fuzz_model_language: an error without a message\n");
      std::abort();
    }
  }
  return 0;
}
