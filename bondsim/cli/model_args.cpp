#include "bondsim/cli/model_args.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace bondsim::cli {

void add_model_args(CLI::App& sub, ModelArgs& args) {
  sub.add_option("MODEL", args.model,
                 "model file: PATH, PATH.bgm or PATH/<basename>.bgm (e.g. models/abb_irb1600)")
      ->required();
  sub.add_option("--lib", args.libs, "extra folder for the model's imports (repeatable)");
  sub.add_option("--set", args.sets, "override a parameter: path=value or path=expression of the parameters declared before it (repeatable)");
}

graph::LoadOptions load_options(const ModelArgs& args) {
  graph::LoadOptions o;
  for (const auto& d : args.libs) o.library_path.emplace_back(d);
  for (const auto& s : args.sets) {
    const auto eq = s.find('=');
    double v = 0.0;
    const char* b = eq == std::string::npos ? nullptr : s.data() + eq + 1;
    const char* e = s.data() + s.size();
    const auto r = b ? std::from_chars(b, e, v) : std::from_chars_result{nullptr, std::errc::invalid_argument};
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw std::runtime_error("--set: '" + s + "', expected path=number or path=expression "
                               "(e.g. --set spring.k=80 or --set spring.k=4*m)");
    const std::string key = s.substr(0, eq);
    if (r.ec == std::errc() && r.ptr == e) {
      if (!std::isfinite(v))
        throw std::runtime_error("--set: '" + s + "', expected a finite number");
      o.parameter_overrides[key] = v;
    } else {
      o.parameter_expressions[key] = s.substr(eq + 1);  // parsed and checked by the front end
    }
  }
  return o;
}

}  // namespace bondsim::cli
