#include "asu_occupancy/ros/occupancy_diagnostics.h"

namespace asu::occupancy {

OccupancyDiagnostics::OccupancyDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private)
    : frames_(nh, nh_private,
              {"insertion", "inserted", "insert", "inserting",
               {"rejected/bad_image", "rejected/no_frame_id", "rejected/insert_failed",
                "dropped/stale_frame", "dropped/no_transform"}}) {}

}  // namespace asu::occupancy
