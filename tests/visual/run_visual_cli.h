#pragma once
// Runs the real bondsim-visual (BONDSIM_VISUAL_EXE, defined by the test target) through
// the shell with its output captured, for the command-line tests.

#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "tests/visual/script_files.h"
#include "tests/visual/temp_dir.h"

namespace bondsim::testing {

struct CliOutcome {
  int code = -1;  // exit status, -1 if it did not exit normally
  std::string out, err;
};

inline std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// `env` is put in front of the command (by default an empty part search path, so only
// the script's own folders are searched).
inline CliOutcome run_visual_cli(const std::vector<std::string>& args, const std::string& env = "BONDSIM_PARTS=") {
  TempDir io;
  std::string cmd = env + " " + shell_quoted(BONDSIM_VISUAL_EXE);
  for (const auto& a : args) cmd += " " + shell_quoted(a);
  cmd += " >" + shell_quoted((io.path() / "out").string()) + " 2>" + shell_quoted((io.path() / "err").string());
  const int status = std::system(cmd.c_str());
  CliOutcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(io.path() / "out");
  r.err = read_text(io.path() / "err");
  return r;
}

}  // namespace bondsim::testing
