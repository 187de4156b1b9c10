#include "asu_telemetry/message_codec.h"

#include "asu_telemetry/lcm_conversions.h"

namespace asu::telemetry {

namespace {

// The LCM type that mirrors each record type.
template <typename T>
struct LcmTypeOf;
template <>
struct LcmTypeOf<RobotPose> {
  using type = asu_lcm::pose_t;
};
template <>
struct LcmTypeOf<Collision> {
  using type = asu_lcm::collision_t;
};
template <>
struct LcmTypeOf<PlannerStatus> {
  using type = asu_lcm::planner_status_t;
};
template <>
struct LcmTypeOf<NbvTarget> {
  using type = asu_lcm::nbv_t;
};
template <>
struct LcmTypeOf<PlanSummary> {
  using type = asu_lcm::path_t;
};
template <>
struct LcmTypeOf<NodeHealth> {
  using type = asu_lcm::health_t;
};
template <>
struct LcmTypeOf<FusionStats> {
  using type = asu_lcm::fusion_status_t;
};
template <>
struct LcmTypeOf<OccupancyStats> {
  using type = asu_lcm::occupancy_status_t;
};
template <>
struct LcmTypeOf<SemanticStats> {
  using type = asu_lcm::semantic_status_t;
};
template <>
struct LcmTypeOf<ObjectList> {
  using type = asu_lcm::objects_t;
};
template <>
struct LcmTypeOf<Grid2d> {
  using type = asu_lcm::grid_t;
};
template <>
struct LcmTypeOf<RefereeScore> {
  using type = asu_lcm::referee_score_t;
};

template <typename LcmType>
std::vector<std::uint8_t> EncodeLcm(const LcmType& msg) {
  std::vector<std::uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

template <typename T>
Status DecodeAs(const void* data, int size, DecodedMessage* out) {
  typename LcmTypeOf<T>::type msg;
  if (msg.decode(data, 0, size) < 0) {
    return Status::Error(std::string(LcmTypeOf<T>::type::getTypeName()) +
                         ": truncated or corrupt (" + std::to_string(size) + " bytes)");
  }
  T record;
  if (Status s = FromLcm(msg, &record); !s.ok()) return s;
  out->utime = msg.utime;
  out->record = std::move(record);
  return Status::Ok();
}

template <typename T>
bool TryDecode(std::int64_t hash, const void* data, int size, DecodedMessage* out, Status* s) {
  if (hash != LcmTypeOf<T>::type::getHash()) return false;
  *s = DecodeAs<T>(data, size, out);
  return true;
}

// Tries every alternative of the Record variant.
template <size_t I = 0>
bool DecodeAny(std::int64_t hash, const void* data, int size, DecodedMessage* out, Status* s) {
  if constexpr (I == std::variant_size_v<Record>) {
    return false;
  } else {
    using T = std::variant_alternative_t<I, Record>;
    return TryDecode<T>(hash, data, size, out, s) || DecodeAny<I + 1>(hash, data, size, out, s);
  }
}

}  // namespace

std::vector<std::uint8_t> Encode(const Record& record, std::int64_t utime) {
  return std::visit(
      [utime](const auto& r) {
        typename LcmTypeOf<std::decay_t<decltype(r)>>::type msg;
        ToLcm(r, utime, &msg);
        return EncodeLcm(msg);
      },
      record);
}

Status Decode(const void* data, int size, DecodedMessage* out) {
  if (size < 8) return Status::Error("message of " + std::to_string(size) + " bytes: too short");
  const auto* b = static_cast<const std::uint8_t*>(data);
  std::uint64_t hash = 0;
  for (int i = 0; i < 8; ++i) hash = (hash << 8) | b[i];
  Status s = Status::Ok();
  if (!DecodeAny(static_cast<std::int64_t>(hash), data, size, out, &s)) {
    return Status::Error("unknown LCM type (fingerprint " + std::to_string(hash) +
                         "): not an asu_lcm message");
  }
  return s;
}

const char* LcmTypeName(const Record& record) {
  return std::visit(
      [](const auto& r) { return LcmTypeOf<std::decay_t<decltype(r)>>::type::getTypeName(); },
      record);
}

}  // namespace asu::telemetry
