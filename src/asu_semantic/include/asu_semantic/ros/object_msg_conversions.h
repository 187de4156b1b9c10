// The object side of the semantic node: the tracker's input from the map, and its output as
// asu_msgs/SemanticObjects and RViz markers. Free functions, tested without a roscore.
#pragma once

#include <asu_msgs/SemanticObjects.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <vector>

#include "asu_semantic/object_tracker.h"
#include "asu_semantic/ros/semantic_msg_conversions.h"

namespace asu::semantic {

// Every surface voxel of the store with its argmax label and that label's probability, in block
// order then voxel order (ObjectTracker::update does not depend on the order).
std::vector<LabeledVoxel> LabeledVoxelsOf(const SemanticBlockStore& blocks);

void ToSemanticObjectMsg(const ObjectInstance& instance, asu_msgs::SemanticObject* msg);
// Every current instance and the ids removed by this update (plus `extra_removed`, e.g. the
// instances dropped by a tracker reset), ascending.
void ToSemanticObjectsMsg(const ObjectUpdate& update, const std::vector<ObjectId>& extra_removed,
                          const std_msgs::Header& header, asu_msgs::SemanticObjects* msg);

// Marker namespaces: one box (CUBE, translucent, class colour) per object and one
// TEXT_VIEW_FACING label ("chair 0.83": class name and mean confidence) above it; marker id =
// object id in both. Every current object is sent (ADD), so the latest array is complete on its
// own; the removed ids get DELETE in both namespaces.
constexpr const char* kObjectBoxNamespace = "semantic_objects";
constexpr const char* kObjectLabelNamespace = "semantic_object_labels";
void ToObjectMarkers(const ObjectUpdate& update, const std::vector<ObjectId>& extra_removed,
                     const std_msgs::Header& header, visualization_msgs::MarkerArray* markers);

}  // namespace asu::semantic
