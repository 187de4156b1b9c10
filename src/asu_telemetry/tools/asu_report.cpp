// asu_report RUN.lcmlog [--bag RUN.bag] --out DIR: headless analysis of a run (README.md).
#include <cstdio>
#include <cstring>
#include <string>

#include "asu_telemetry/report_tool.h"

namespace {

void Usage(std::FILE* out = stderr) {
  std::fprintf(out,
               "usage: asu_report RUN.lcmlog [--bag RUN.bag] --out DIR [--no-plots]\n"
               "                  [--plotter plot_report.py] [--python /usr/bin/python3]\n"
               "Writes DIR/report.md, report.json, series.json and PNG plots (no display "
               "needed).\nExit: 0 done, 1 report written but plots or the bag failed, 2 bad "
               "arguments or unreadable log.\n");
}

}  // namespace

int main(int argc, char** argv) {
  asu::telemetry::ReportOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    bool ok = true;
    if (a == "--bag") {
      ok = value(&o.bag_path);
    } else if (a == "--out") {
      ok = value(&o.out_dir);
    } else if (a == "--plotter") {
      ok = value(&o.plotter);
    } else if (a == "--python") {
      ok = value(&o.python);
    } else if (a == "--no-plots") {
      o.plots = false;
    } else if (a == "-h" || a == "--help") {
      Usage(stdout);
      return 0;
    } else if (!a.empty() && a[0] != '-' && o.log_path.empty()) {
      o.log_path = a;
    } else {
      ok = false;
    }
    if (!ok) {
      std::fprintf(stderr, "asu_report: bad argument '%s'\n", a.c_str());
      Usage();
      return 2;
    }
  }
  if (o.log_path.empty() || o.out_dir.empty()) {
    Usage();
    return 2;
  }
  asu::telemetry::ReportResult result;
  if (asu::Status s = asu::telemetry::WriteReport(o, &result); !s.ok()) {
    std::fprintf(stderr, "asu_report: %s\n", s.message().c_str());
    return 2;
  }
  const auto& f = result.figures;
  std::printf("asu_report: %s/report.md: %.1f s simulated, %.2f m, %llu messages, %d plots\n",
              o.out_dir.c_str(), f.sim_duration_s, f.distance_m,
              static_cast<unsigned long long>(f.events), result.plots_written);
  if (!result.plot_error.empty()) {
    std::fprintf(stderr, "asu_report: %s\n", result.plot_error.c_str());
    return 1;
  }
  return 0;
}
