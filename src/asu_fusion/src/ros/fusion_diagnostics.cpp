#include "asu_fusion/ros/fusion_diagnostics.h"

namespace asu::fusion {

FusionDiagnostics::FusionDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private)
    : frames_(nh, nh_private,
              {"integration", "integrated", "integrate", "integrating",
               {"rejected/bad_camera_info", "rejected/size_mismatch", "rejected/bad_encoding",
                "rejected/no_valid_depth", "rejected/integration_failed", "dropped/no_transform"}},
              [this](diagnostic_updater::DiagnosticStatusWrapper& stat) {
                stat.add("blocks", num_blocks_);
                stat.add("max_blocks", max_blocks_);
                return max_blocks_ > 0 && num_blocks_ >= max_blocks_
                           ? std::string("volume full (~max_blocks): new blocks are refused")
                           : std::string();
              }) {}

}  // namespace asu::fusion
