// `bondsim sweep MODEL --set k=1e5:1e6:10 [--set c=1,2] --out DIR [--jobs N] [--emit-jobs]
//   [--t-end S] [--output-interval S] [--rtol R] [--atol A] [--lib DIR]`
// Runs every combination of the swept parameters as an independent `bondsim run`
// process (at most N at a time), one CSV each in DIR and DIR/summary.csv; or, with
// --emit-jobs, prints those commands one per line (for GNU parallel or a job array).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "bondsim/cli/commands.h"
#include "bondsim/cli/sweep_plan.h"

namespace bondsim::cli {

namespace {

struct SweepArgs {
  std::string model;
  std::vector<std::string> libs, sets;
  std::string out;
  unsigned jobs = 0;
  bool emit = false;
  std::string t_end, output_interval, rtol, atol;
};

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the bondsim executable (/proc/self/exe)");
  return p.string();
}

pid_t start(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

int sweep_command(const SweepArgs& a) {
  std::vector<SweepAxis> axes;
  for (const auto& s : a.sets) axes.push_back(parse_sweep_axis(s));
  // Absolute paths: the emitted commands may run elsewhere (a job array's working folder).
  const std::string out = std::filesystem::absolute(a.out).lexically_normal().string();
  std::vector<std::string> base = {self_executable(), "run", std::filesystem::absolute(a.model).lexically_normal().string()};
  for (const auto& l : a.libs) base.insert(base.end(), {"--lib", std::filesystem::absolute(l).string()});
  const std::pair<const char*, const std::string*> options[] = {
      {"--t-end", &a.t_end}, {"--output-interval", &a.output_interval}, {"--rtol", &a.rtol}, {"--atol", &a.atol}};
  for (const auto& [flag, value] : options)
    if (!value->empty()) base.insert(base.end(), {flag, *value});
  const std::vector<SweepRun> runs = plan_sweep(axes, base, out);

  if (a.emit) {
    for (const SweepRun& r : runs) {
      std::string line;
      for (const auto& arg : r.argv) line += (line.empty() ? "" : " ") + shell_quote(arg);
      std::cout << line << "\n";
    }
    return 0;
  }
  std::filesystem::create_directories(a.out);
  const unsigned jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::map<pid_t, std::size_t> running;
  std::vector<int> status(runs.size(), -1);
  std::size_t next = 0;
  while (next < runs.size() || !running.empty()) {
    while (next < runs.size() && running.size() < jobs) {
      const auto log = std::filesystem::path(a.out) / (runs[next].csv.substr(0, runs[next].csv.size() - 4) + ".log");
      running.emplace(start(runs[next].argv, log), next);
      ++next;
    }
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, 0);
    if (pid < 0) throw std::runtime_error("waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    status[it->second] = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    running.erase(it);
  }
  std::ofstream summary(std::filesystem::path(a.out) / "summary.csv");
  summary << "run,csv,exit_status";
  for (const SweepAxis& ax : axes) summary << "," << ax.path;
  summary << "\n";
  std::size_t failed = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    summary << k + 1 << "," << runs[k].csv << "," << status[k];
    for (double v : runs[k].values) summary << "," << number_text(v);
    summary << "\n";
    if (status[k] != 0) ++failed;
  }
  if (!summary) throw std::runtime_error("cannot write " + (std::filesystem::path(a.out) / "summary.csv").string());
  if (failed > 0) {
    std::cerr << "bondsim sweep: " << failed << " of " << runs.size() << " runs failed (exit status in "
              << (std::filesystem::path(a.out) / "summary.csv").string() << ", messages in run_NNNN.log)\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand("sweep", "run a model for every combination of swept parameters");
  sub->add_option("MODEL", args->model, "model file (or folder / name without .bgm)")->required();
  sub->add_option("--set", args->sets, "path=LO:HI:N (N values), path=A,B,C or path=VALUE (repeatable)")->required();
  sub->add_option("--out", args->out, "folder for run_NNNN.csv, run_NNNN.log and summary.csv")->required();
  sub->add_option("--jobs", args->jobs, "runs at a time (default: the number of cores)");
  sub->add_flag("--emit-jobs", args->emit, "print one `bondsim run` command per line instead of running them");
  sub->add_option("--lib", args->libs, "extra folder for the model's imports (repeatable)");
  sub->add_option("--t-end", args->t_end, "end time, s (each run)");
  sub->add_option("--output-interval", args->output_interval, "output interval, s (each run)");
  sub->add_option("--rtol", args->rtol, "relative tolerance (each run)");
  sub->add_option("--atol", args->atol, "absolute tolerance (each run)");
  sub->callback([args, &exit_code] { exit_code = sweep_command(*args); });
}

}  // namespace bondsim::cli
