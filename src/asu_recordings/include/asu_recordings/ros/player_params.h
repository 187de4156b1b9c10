// The player's private parameters into PlayerConfig (names are the fields, see README.md), and
// the same options from a command line for the bag mode, which runs without a ROS master.
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_recordings/player_config.h"

namespace asu::recordings {

// A wrong type or an impossible value is an error naming the parameter.
Status LoadPlayerParams(const ros::NodeHandle& nh, PlayerConfig* config);

// "DIR --bag OUT.bag [--format F] [--depth-encoding E] [--camera NAME] [--fx F --fy F --cx C
// --cy C] [--max-frames N] [--start-frame N] [--no-floor-fit] [--require-floor]
// [--no-wall-alignment] [--T-map-world 'x y z qx qy qz qw'] [--frame-rate HZ]
// [--depth-units-per-m U] [--info JSON]".
Status ParsePlayerArgs(const std::vector<std::string>& args, PlayerConfig* config,
                       std::string* bag_path);

}  // namespace asu::recordings
