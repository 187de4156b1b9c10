// The report's files: report.md (for people), report.json (the figures, for scripts and tests) and
// series.json (the curves and map layers the plotter draws). JSON keys carry their units.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "asu_telemetry/log_reader.h"
#include "asu_telemetry/run_analysis.h"

namespace asu::telemetry {

// report.json's "report_version"; README.md says what changed between versions.
inline constexpr int kReportJsonVersion = 2;

struct ReportInputs {
  std::string log_path;
  std::string bag_path;            // empty: no rosbag given
  std::vector<std::string> plots;  // PNG files written, relative to the report folder
  std::string plot_error;          // why plots are missing, when they are
  nlohmann::json bag_summary;      // the plotter's rosbag figures (null without a bag)
};

std::string ReportMarkdown(const RunFigures& figures, const ReportInputs& inputs);
nlohmann::json FiguresJson(const RunFigures& figures);
nlohmann::json SeriesJson(const RunLog& log);

}  // namespace asu::telemetry
