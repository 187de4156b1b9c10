// The recording as a rosbag instead of live topics: the same messages as the live player
// (/tf, /camera/{rgb,depth}/{image_raw,camera_info}) stamped with the recording's time, for
// `rosbag play --clock` later. Unreadable frames are skipped and counted as in live playback.
#pragma once

#include <string>

#include "asu_core/status.h"
#include "asu_recordings/player_config.h"

namespace asu::recordings {

// Writes to PATH.tmp and renames at the end, so an interrupted run leaves no half bag under the
// name. Fails when the bag cannot be written or no frame could be.
Status WriteRecordingBag(const PlayerConfig& config, const PreparedRecording& recording,
                         const std::string& path, PlaybackCounts* counts);

}  // namespace asu::recordings
