// asu_bench: the paper's experiments (Section 4) headless: every scene x method of the sweep runs
// the whole loop in simulated time (src/asu_bench/bench_run.h); then the report (scripts/
// bench_report.py) writes metrics.csv, summary.json, report.md and plots/ into --out.
//   asu_bench [options]                 (asu_bench --help lists them)
//   asu_bench merge --out DIR SHARD_DIR...
// --jobs N runs N runs at a time, each in its own process (ODE's caches are per process).
// Completed runs in --out are not run again: an interrupted sweep continues where it stopped.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "asu_bench/bench_run.h"

namespace {

using namespace asu;
using namespace asu::bench;
namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop = 0;  // SIGINT / SIGTERM: stop the workers, keep finished runs
void OnStopSignal(int) { g_stop = 1; }

std::string ProgressPath(const BenchOptions& o, const std::string& run_id) {
  return (fs::path(o.out_dir) / ".progress" / run_id).string();
}

std::string FormatDuration(double s) {
  if (!(s >= 0.0) || s > 1e7) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  return buf;
}

// The sweep's progress in simulated seconds: a finished run counts its length, a running one its
// progress, a waiting one the mean length of the finished ones (the time limit before any).
class ProgressBar {
 public:
  ProgressBar(std::size_t runs, double max_sim_time_s)
      : runs_(runs), max_sim_time_s_(max_sim_time_s), tty_(isatty(STDERR_FILENO)) {}
  void finished(double sim_s) {
    ++done_;
    done_sim_s_ += sim_s;
  }
  void failed() { ++failed_; }
  void print(const std::map<std::string, double>& running, bool force) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    if (!force && !tty_ && elapsed - last_print_s_ < 30.0) return;
    last_print_s_ = elapsed;
    double running_sim = 0.0;
    for (const auto& [id, t] : running) running_sim += t;
    const std::size_t waiting = runs_ - done_ - failed_ - running.size();
    const double mean = done_ > 0 ? done_sim_s_ / static_cast<double>(done_) : max_sim_time_s_;
    double left = static_cast<double>(waiting) * mean;
    for (const auto& [id, t] : running) left += std::max(0.0, mean - t);
    const double worked = done_sim_s_ + running_sim;
    const double total = worked + left;
    const double fraction = total > 0.0 ? worked / total : 1.0;
    const double eta = worked > 0.0 ? elapsed * left / worked : -1.0;
    const int width = 30;
    const int fill = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr, "%s[%s%s] %3.0f%%  %zu/%zu runs done%s, %zu running  elapsed %s  ETA %s%s",
                 tty_ ? "\r" : "", std::string(fill, '#').c_str(),
                 std::string(width - fill, '.').c_str(), 100.0 * fraction, done_, runs_,
                 failed_ ? (", " + std::to_string(failed_) + " failed").c_str() : "",
                 running.size(), FormatDuration(elapsed).c_str(), FormatDuration(eta).c_str(),
                 tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void end() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t runs_, done_ = 0, failed_ = 0;
  double max_sim_time_s_, done_sim_s_ = 0.0, last_print_s_ = -1e9;
  bool tty_;
  Clock::time_point start_ = Clock::now();
};

double RunSimLength(const BenchOptions& o, const RunSpec& run) {
  std::ifstream in(RunJsonPath(o, run));
  try {
    return nlohmann::json::parse(in).at("end").at("sim_time_s").get<double>();
  } catch (const std::exception&) {
    return o.max_sim_time_s;
  }
}

int RunReport(const std::string& out_dir, const std::vector<std::string>& inputs) {
  std::string cmd = "python3 '" ASU_BENCH_REPORT_SCRIPT "' --out '" + out_dir + "'";
  for (const std::string& in : inputs) cmd += " '" + in + "'";
  const int rc = std::system(cmd.c_str());
  return (rc == 0) ? 0 : 1;
}

// Runs the child processes of --jobs; returns the number of failed runs, -1 when stopped by
// SIGINT or SIGTERM (the workers are stopped too; complete runs stay).
int RunParallel(const BenchOptions& o, const std::vector<RunSpec>& todo, ProgressBar* bar,
                const std::vector<std::string>& argv) {
  std::map<pid_t, RunSpec> children;
  std::size_t next = 0;
  int failures = 0;
  fs::create_directories(fs::path(o.out_dir) / ".progress");
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  while (next < todo.size() || !children.empty()) {
    if (g_stop) {
      for (const auto& [pid, run] : children) kill(pid, SIGTERM);
      for (const auto& [pid, run] : children) waitpid(pid, nullptr, 0);
      std::fprintf(stderr, "\nasu_bench: stopped; the complete runs are kept in %s (run the same"
                   " command again to continue)\n", o.out_dir.c_str());
      return -1;
    }
    while (next < todo.size() && static_cast<int>(children.size()) < o.jobs) {
      const RunSpec& run = todo[next++];
      std::vector<std::string> args = argv;
      args.push_back("--run");
      args.push_back(run.id());
      const pid_t pid = fork();
      if (pid == 0) {
        std::vector<char*> c;
        for (std::string& a : args) c.push_back(a.data());
        c.push_back(nullptr);
        execv("/proc/self/exe", c.data());
        std::perror("asu_bench: exec");
        _exit(127);
      }
      if (pid < 0) {
        std::perror("asu_bench: fork");
        return failures + static_cast<int>(todo.size() - next + 1);
      }
      children.emplace(pid, run);
    }
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      auto it = children.find(done);
      if (it != children.end()) {
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && RunComplete(o, it->second);
        if (ok) {
          bar->finished(RunSimLength(o, it->second));
        } else {
          bar->failed();
          ++failures;
          std::fprintf(stderr, "\nasu_bench: run %s failed (see the messages above)\n",
                       it->second.id().c_str());
        }
        fs::remove(ProgressPath(o, it->second.id()));
        children.erase(it);
      }
      continue;
    }
    std::map<std::string, double> running;
    for (const auto& [pid, run] : children) {
      double t = 0.0;
      std::ifstream in(ProgressPath(o, run.id()));
      if (in >> t) running[run.id()] = t;
      else running[run.id()] = 0.0;
    }
    bar->print(running, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  return failures;
}

int Sweep(BenchOptions o, const std::vector<std::string>& argv) {
  if (!o.run_only.empty()) {  // a worker of --jobs: one run, progress through a file
    for (const RunSpec& run : AllRuns(o)) {
      if (run.id() != o.run_only) continue;
      const std::string progress = ProgressPath(o, run.id());
      const Status s = RunAndWrite(run, o, [&](double t) {
        std::ofstream(progress + ".tmp") << t << "\n";
        std::error_code ec;
        fs::rename(progress + ".tmp", progress, ec);
      });
      if (!s.ok()) std::cerr << "asu_bench: " << run.id() << ": " << s.message() << "\n";
      return s.ok() ? 0 : 1;
    }
    std::cerr << "asu_bench: --run: no run named " << o.run_only << " in this sweep\n";
    return 2;
  }
  const std::vector<RunSpec> mine = ShardRuns(o);
  std::vector<RunSpec> todo;
  for (const RunSpec& r : mine) {
    if (!RunComplete(o, r)) todo.push_back(r);
  }
  std::fprintf(stderr, "asu_bench: %zu runs in this shard (%d/%d), %zu already complete in %s\n",
               mine.size(), o.shard_index, o.shard_count, mine.size() - todo.size(),
               o.out_dir.c_str());
  ProgressBar bar(todo.size(), o.max_sim_time_s);
  int failures = 0;
  if (o.jobs > 1) {
    failures = RunParallel(o, todo, &bar, argv);
    if (failures < 0) return 130;
  } else {
    for (const RunSpec& run : todo) {
      std::map<std::string, double> running{{run.id(), 0.0}};
      bar.print(running, true);
      const Status s = RunAndWrite(run, o, [&](double t) {
        running[run.id()] = t;
        bar.print(running, false);
      });
      if (s.ok()) {
        bar.finished(RunSimLength(o, run));
      } else {
        bar.failed();
        ++failures;
        std::fprintf(stderr, "\nasu_bench: %s: %s\n", run.id().c_str(), s.message().c_str());
      }
    }
  }
  bar.print({}, true);
  bar.end();
  std::error_code ec;
  fs::remove(fs::path(o.out_dir) / ".progress", ec);  // when empty: another sweep may share --out
  if (o.plots && RunReport(o.out_dir, {o.out_dir}) != 0) {
    std::fprintf(stderr, "asu_bench: the report failed\n");
    return 1;
  }
  if (failures) std::fprintf(stderr, "asu_bench: %d runs failed\n", failures);
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << BenchUsage();
    return 0;
  }
  if (!args.empty() && args[0] == "merge") {
    std::string out;
    std::vector<std::string> inputs;
    for (std::size_t i = 1; i < args.size(); ++i) {
      if (args[i] == "--out" && i + 1 < args.size()) out = args[++i];
      else inputs.push_back(args[i]);
    }
    if (out.empty() || inputs.empty()) {
      std::cerr << BenchUsage();
      return 2;
    }
    return RunReport(out, inputs);
  }
  BenchOptions options;
  options.model_path = ASU_BENCH_DEFAULT_MODEL;
  options.default_world = ASU_BENCH_DEFAULT_WORLD;
  if (Status s = ParseBenchArgs(args, &options); !s.ok()) {
    std::cerr << "asu_bench: " << s.message() << "\n" << BenchUsage();
    return 2;
  }
  options.repo_root = ASU_BENCH_REPO_ROOT;
  options.command = PortableCommandLine(args, options.repo_root);
  std::vector<std::string> child_argv{"asu_bench"};
  child_argv.insert(child_argv.end(), args.begin(), args.end());
  return Sweep(options, child_argv);
}
