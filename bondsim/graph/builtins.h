#pragma once
// Compile-time builtin functions: called while a model is elaborated, with constant
// arguments (numbers, vectors, matrices or strings), returning a constant.  Other
// libraries add their own (the multibody library adds mesh_volume("PART"),
// mesh_com("PART"), mesh_inertia("PART")) before models are loaded:
//
//   bondsim::graph::builtin_registry().add({"mesh_volume", 1, 1, "mesh_volume(part)",
//       [](const std::vector<BuiltinArg>& args, const BuiltinContext& ctx) { ... }});
//
// A builtin reports bad input by throwing SourceError at ctx.where (or any
// std::exception, which is reported at the call's location).

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"

namespace bondsim::graph {

struct ConstMatrix {
  int rows = 1, cols = 1;
  std::vector<double> values;  // row-major
  static ConstMatrix scalar(double v) { return {1, 1, {v}}; }
};

struct BuiltinArg {
  bool is_string = false;
  std::string text;    // when is_string
  ConstMatrix number;  // otherwise
};

struct BuiltinContext {
  SourceLoc where;                            // the call in the model text
  std::filesystem::path model_file;                // the model being loaded
  std::vector<std::filesystem::path> library_path; // LoadOptions::library_path
};

struct Builtin {
  std::string name;
  int min_args = 0, max_args = 0;
  std::string signature;  // shown in errors, e.g. "mesh_volume(part)"
  std::function<ConstMatrix(const std::vector<BuiltinArg>&, const BuiltinContext&)> fn;
};

class BuiltinRegistry {
 public:
  // Adds or replaces a builtin.  Names of the language's own functions (sin, cross, ...)
  // cannot be taken: they are resolved first.
  void add(Builtin b);
  const Builtin* find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, Builtin> table_;
};

// The process-wide registry consulted by load_model.
BuiltinRegistry& builtin_registry();

}  // namespace bondsim::graph
