#include "asu_telemetry/ros/bridge_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include "asu_ros_common/ros/param_reader.h"

namespace asu::telemetry {

namespace {

std::string ChannelKeys() {
  std::string keys;
  for (Channel c : kAllChannels) keys += (keys.empty() ? "" : ", ") + ChannelKey(c);
  return keys;
}

// ~max_rate_hz: a dictionary channel key -> rate (Hz); channels not named keep their default.
Status ReadRates(const ros::NodeHandle& nh, ChannelConfig* channels) {
  if (!nh.hasParam("max_rate_hz")) return Status::Ok();
  XmlRpc::XmlRpcValue rates;
  nh.getParam("max_rate_hz", rates);
  if (rates.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    return Status::Error("parameter ~max_rate_hz must be a dictionary channel -> Hz (" +
                         ChannelKeys() + ")");
  }
  for (auto it = rates.begin(); it != rates.end(); ++it) {
    Channel c;
    if (!ChannelFromKey(it->first, &c)) {
      return Status::Error("parameter ~max_rate_hz/" + it->first + ": unknown channel (" +
                           ChannelKeys() + ")");
    }
    XmlRpc::XmlRpcValue& v = it->second;
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
      channels->maxRateHz(c) = static_cast<int>(v);
    } else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      channels->maxRateHz(c) = static_cast<double>(v);
    } else {
      return Status::Error("parameter ~max_rate_hz/" + it->first + " must be a number (Hz)");
    }
  }
  return Status::Ok();
}

}  // namespace

Status LoadBridgeParams(const ros::NodeHandle& nh, BridgeParams* p) {
  using ros_common::ReadParam;
  std::string e;
  PublisherConfig& pub = p->publisher;
  const bool ok = ReadParam(nh, "lcm_url", &p->lcm_url, &e) &&
                  ReadParam(nh, "channel_prefix", &pub.channels.prefix, &e) &&
                  ReadParam(nh, "lcm_retry_period_s", &pub.retry_period_s, &e) &&
                  ReadParam(nh, "map_frame", &p->map_frame, &e) &&
                  ReadParam(nh, "base_frame", &p->base_frame, &e) &&
                  ReadParam(nh, "pan_frame", &p->pan_frame, &e) &&
                  ReadParam(nh, "max_path_poses", &p->max_path_poses, &e);
  if (!ok) return Status::Error(e);
  if (Status s = ReadRates(nh, &pub.channels); !s.ok()) return s;
  if (Status s = pub.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  if (p->lcm_url.empty()) return Status::Error("parameter ~lcm_url must not be empty");
  if (p->map_frame.empty() || p->base_frame.empty() || p->pan_frame.empty()) {
    return Status::Error("parameters ~map_frame, ~base_frame and ~pan_frame must not be empty");
  }
  if (p->max_path_poses < 2 || p->max_path_poses > 100000) {
    return Status::Error("parameter ~max_path_poses must be in [2, 100000]");
  }
  return Status::Ok();
}

}  // namespace asu::telemetry
