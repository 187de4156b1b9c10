// Typed reading of a node's private parameters into config fields. A parameter that is absent
// keeps the field's default; one that is present with the wrong type is an error naming it, so the
// node stops at start-up instead of running on a silent default (ARCHITECTURE.md habit 2).
#pragma once

#include <ros/node_handle.h>

#include <cstddef>
#include <string>

namespace asu::ros_common {

template <typename T>
bool ReadParam(const ros::NodeHandle& nh, const std::string& name, T* value, std::string* error) {
  if (!nh.hasParam(name)) return true;
  if (nh.getParam(name, *value)) return true;
  *error = "parameter ~" + name + " has the wrong type";
  return false;
}

// An unsigned count read through an int parameter (rosparam has no unsigned type); negative
// values are an error naming the parameter.
template <typename Unsigned>
bool ReadCountParam(const ros::NodeHandle& nh, const std::string& name, Unsigned* value,
                    std::string* error) {
  int v = static_cast<int>(*value);
  if (!ReadParam(nh, name, &v, error)) return false;
  if (v < 0) {
    *error = "parameter ~" + name + " must be >= 0";
    return false;
  }
  *value = static_cast<Unsigned>(v);
  return true;
}

}  // namespace asu::ros_common
