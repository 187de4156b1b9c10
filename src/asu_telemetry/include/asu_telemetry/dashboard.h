// The monitor's text: one screen of pose, planner, map and health from a TelemetryState, in plain
// text or with ANSI colours (levels, stale data). No cursor control here: the caller clears the
// screen between frames, so a snapshot is the same text a script gets from --once.
#pragma once

#include <string>

#include "asu_telemetry/telemetry_state.h"

namespace asu::telemetry {

struct DashboardOptions {
  std::string url;             // shown in the title
  bool color = false;          // ANSI colours
  int width = 120;             // lines are cut to this many columns (0 = no limit)
  double stale_after_s = 3.0;  // data older than this is marked stale
};

std::string RenderDashboard(const TelemetryState& state, double now_s,
                            const DashboardOptions& options);

}  // namespace asu::telemetry
