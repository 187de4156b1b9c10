// Encoding of telemetry structs into LCM bytes and decoding of LCM bytes back into structs.
// Decoding picks the type from the message's fingerprint (its first 8 bytes), not from the channel
// name, so readers work with any channel prefix and a mislabelled channel cannot be misread.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "asu_core/status.h"
#include "asu_telemetry/telemetry_types.h"

namespace asu::telemetry {

using Record =
    std::variant<RobotPose, Collision, PlannerStatus, NbvTarget, PlanSummary, NodeHealth,
                 FusionStats, OccupancyStats, SemanticStats, ObjectList, Grid2d, RefereeScore>;

struct DecodedMessage {
  std::int64_t utime = 0;  // the sender's wall time (microseconds since the epoch)
  Record record;
};

// The LCM bytes of a record, stamped with utime.
std::vector<std::uint8_t> Encode(const Record& record, std::int64_t utime);

// Errors: too short, an unknown fingerprint (not an ASU type), a truncated or corrupt body, or a
// field FromLcm refuses.
Status Decode(const void* data, int size, DecodedMessage* out);

// "pose_t", "health_t", ...: the LCM type name of a record.
const char* LcmTypeName(const Record& record);

}  // namespace asu::telemetry
