// `bondsim graph MODEL [--out FILE.dot|.png|.svg]`: the model's bond graph as Graphviz
// dot (stdout without --out), or rendered to PNG/SVG by Graphviz's `dot` program.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "bondsim/cli/commands.h"
#include "bondsim/cli/model_args.h"
#include "bondsim/graph/graphviz.h"
#include "bondsim/graph/load_model.h"

extern char** environ;

namespace bondsim::cli {

namespace {

namespace fs = std::filesystem;

struct GraphArgs {
  ModelArgs model;
  std::string out;
};

// The `dot` executable on PATH, or empty.
fs::path find_dot() {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  const std::string p(path);
  std::size_t b = 0;
  while (b <= p.size()) {
    std::size_t e = p.find(':', b);
    if (e == std::string::npos) e = p.size();
    const fs::path candidate = fs::path(e > b ? p.substr(b, e - b) : ".") / "dot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    b = e + 1;
  }
  return {};
}

// Runs `dot -T<format> -o <out> <input>`; returns its exit status (or -1 if it cannot start).
int run_dot(const fs::path& dot, const std::string& format, const fs::path& input, const fs::path& out) {
  std::string a0 = dot.string(), a1 = "-T" + format, a2 = "-o", a3 = out.string(), a4 = input.string();
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, a0.c_str(), nullptr, nullptr, argv, environ) != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int graph_command(const GraphArgs& a) {
  const graph::LoadedModel loaded = graph::load_model(a.model.model, load_options(a.model));
  const std::string dot_text = graph::to_dot(loaded.graph, loaded.system.name);
  if (a.out.empty()) {
    std::cout << dot_text;
    return 0;
  }
  const fs::path out(a.out);
  const std::string ext = out.extension().string();
  if (ext == ".dot" || ext == ".gv") {
    std::ofstream f(out);
    f << dot_text;
    if (!f.flush()) {
      std::cerr << "bondsim graph: error: cannot write " << out.string() << "\n";
      return 1;
    }
    return 0;
  }
  if (ext != ".png" && ext != ".svg") {
    std::cerr << "bondsim graph: error: found output '" << a.out << "', expected a .dot, .png or .svg file\n";
    return 2;
  }
  const fs::path dot = find_dot();
  if (dot.empty()) {
    std::cerr << "bondsim graph: error: Graphviz 'dot' is not on PATH, so " << ext.substr(1)
              << " cannot be drawn; install graphviz or write the dot text with --out "
              << fs::path(out).replace_extension(".dot").string() << "\n";
    return 1;
  }
  // dot reads the text from a file next to the output, removed afterwards.
  fs::path tmp = out;
  tmp += ".tmp-" + std::to_string(::getpid()) + ".dot";
  {
    std::ofstream f(tmp);
    f << dot_text;
    if (!f.flush()) {
      std::cerr << "bondsim graph: error: cannot write " << tmp.string() << "\n";
      return 1;
    }
  }
  const int rc = run_dot(dot, ext.substr(1), tmp, out);
  std::error_code ec;
  fs::remove(tmp, ec);
  if (rc != 0) {
    std::cerr << "bondsim graph: error: " << dot.string() << " failed (status " << rc << ") drawing "
              << out.string() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_graph_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<GraphArgs>();
  CLI::App* sub = app.add_subcommand("graph", "the model's bond graph as Graphviz dot, or PNG/SVG through dot");
  add_model_args(*sub, a->model);
  sub->add_option("--out", a->out, "FILE.dot, FILE.png or FILE.svg (default: dot text on stdout)");
  sub->callback([a, &exit_code] { exit_code = graph_command(*a); });
}

}  // namespace bondsim::cli
