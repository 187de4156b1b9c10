#include "asu_telemetry/report_tool.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "asu_telemetry/log_reader.h"
#include "asu_telemetry/report_writer.h"

extern char** environ;

namespace asu::telemetry {

namespace fs = std::filesystem;

namespace {

Status WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) return Status::Error("cannot write " + path.string());
  return Status::Ok();
}

// Runs argv with MPLBACKEND=Agg added to the environment; returns the exit code (-1: not run).
int Run(const std::vector<std::string>& argv, std::string* error) {
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "MPLBACKEND=", 11) != 0) env_strings.emplace_back(*e);
  }
  env_strings.emplace_back("MPLBACKEND=Agg");
  std::vector<char*> args, env;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (const std::string& e : env_strings) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);
  pid_t pid = 0;
  if (const int rc = posix_spawn(&pid, argv[0].c_str(), nullptr, nullptr, args.data(), env.data());
      rc != 0) {
    *error = "cannot run " + argv[0] + ": " + std::strerror(rc);
    return -1;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) {
    *error = "waitpid failed";
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs the plotter; fills the PNG list, the bag figures, and what went wrong.
void Plot(const ReportOptions& o, const fs::path& out, ReportInputs* inputs) {
  const std::string plotter = o.plotter.empty() ? DefaultPlotterPath() : o.plotter;
  if (!fs::exists(plotter)) {
    inputs->plot_error = "plotter " + plotter + " not found (--plotter FILE)";
    return;
  }
  std::vector<std::string> argv = {
      o.python, plotter, "--series", (out / "series.json").string(), "--out", out.string()};
  if (!o.bag_path.empty()) {
    argv.push_back("--bag");
    argv.push_back(o.bag_path);
  }
  std::error_code ec;
  fs::remove(out / "plots.json", ec);  // never read a stale one
  std::string error;
  const int rc = Run(argv, &error);
  std::ifstream in(out / "plots.json");
  nlohmann::json plots = nlohmann::json::parse(in, nullptr, false);
  if (plots.is_discarded() || !plots.is_object()) {
    inputs->plot_error = rc < 0
                             ? error
                             : "the plotter (" + plotter + ") exited with " + std::to_string(rc) +
                                   " and wrote no plots.json; is python3-matplotlib installed?";
    return;
  }
  for (const auto& p : plots.value("plots", nlohmann::json::array())) {
    inputs->plots.push_back(p.get<std::string>());
  }
  if (plots.contains("bag") && !plots["bag"].is_null()) inputs->bag_summary = plots["bag"];
  for (const auto& e : plots.value("errors", nlohmann::json::array())) {
    inputs->plot_error += (inputs->plot_error.empty() ? "" : "; ") + e.get<std::string>();
  }
}

}  // namespace

std::string DefaultPlotterPath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(exe.parent_path() / "plot_report.py")) {
    return (exe.parent_path() / "plot_report.py").string();
  }
  return ASU_TELEMETRY_PLOTTER;
}

Status WriteReport(const ReportOptions& o, ReportResult* result) {
  RunLog log;
  if (Status s = ReadLcmLog(o.log_path, &log); !s.ok()) return s;
  if (!o.bag_path.empty() && !fs::exists(o.bag_path)) {
    return Status::Error("rosbag '" + o.bag_path + "' does not exist");
  }
  const fs::path out(o.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return Status::Error("cannot create " + o.out_dir + ": " + ec.message());
  result->figures = AnalyzeRun(log);
  if (Status s = WriteText(out / "report.json", FiguresJson(result->figures).dump(1) + "\n");
      !s.ok()) {
    return s;
  }
  if (Status s = WriteText(out / "series.json", SeriesJson(log).dump()); !s.ok()) return s;
  ReportInputs inputs;
  inputs.log_path = o.log_path;
  inputs.bag_path = o.bag_path;
  if (o.plots) {
    Plot(o, out, &inputs);
  } else {
    inputs.plot_error = "not drawn (--no-plots)";
  }
  result->plots_written = static_cast<int>(inputs.plots.size());
  result->plot_error = o.plots ? inputs.plot_error : "";
  return WriteText(out / "report.md", ReportMarkdown(result->figures, inputs));
}

}  // namespace asu::telemetry
