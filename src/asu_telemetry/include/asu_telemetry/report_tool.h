// asu_report as a function: reads the LCM log, writes report.json and series.json, runs the
// plotter (scripts/plot_report.py, matplotlib Agg: no display), and writes report.md.
#pragma once

#include <string>

#include "asu_core/status.h"
#include "asu_telemetry/run_analysis.h"

namespace asu::telemetry {

struct ReportOptions {
  std::string log_path;
  std::string bag_path;  // optional
  std::string out_dir;
  bool plots = true;
  std::string plotter;                      // plot_report.py; empty = found next to the program
  std::string python = "/usr/bin/python3";  // Debian's python (matplotlib, rosbag), not a pyenv one
};

struct ReportResult {
  RunFigures figures;
  int plots_written = 0;
  std::string plot_error;  // empty when every plot (and the bag) was done
};

// An error when the log cannot be read or the folder not written; plot failures are reported in
// result->plot_error and in report.md, and the report is still written.
Status WriteReport(const ReportOptions& options, ReportResult* result);

// Where plot_report.py is: next to the running program (an install), else the source folder.
std::string DefaultPlotterPath();

}  // namespace asu::telemetry
