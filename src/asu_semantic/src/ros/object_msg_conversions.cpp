#include "asu_semantic/ros/object_msg_conversions.h"

#include <algorithm>
#include <cstdio>

namespace asu::semantic {
namespace {

geometry_msgs::Point PointMsg(const Eigen::Vector3d& p) {
  geometry_msgs::Point m;
  m.x = p.x();
  m.y = p.y();
  m.z = p.z();
  return m;
}

// The removed ids of the update and the extra ones, ascending and unique.
std::vector<ObjectId> RemovedIds(const ObjectUpdate& update, const std::vector<ObjectId>& extra) {
  std::vector<ObjectId> ids = update.removed_ids;
  ids.insert(ids.end(), extra.begin(), extra.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

visualization_msgs::Marker BaseMarker(const std_msgs::Header& header, const char* ns, ObjectId id) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = static_cast<int>(id);
  m.pose.orientation.w = 1.0;
  return m;
}

}  // namespace

std::vector<LabeledVoxel> LabeledVoxelsOf(const SemanticBlockStore& blocks) {
  std::vector<LabeledVoxel> voxels;
  std::size_t n = 0;
  for (const auto& kv : blocks) n += kv.second.numVoxels();
  voxels.reserve(n);
  for (const BlockIndex& index : AllBlockIndices(blocks)) {
    const SemanticBlock& b = blocks.at(index);
    for (std::size_t i = 0; i < b.numVoxels(); ++i) {
      LabeledVoxel v;
      v.index = GlobalVoxelIndex(index, b.voxels[i]);
      v.class_id = b.label[i];
      // Clamped: a softmax of float logits can round a hair above 1.
      v.confidence = std::clamp(b.probOf(i)[b.label[i]], 0.0f, 1.0f);
      voxels.push_back(v);
    }
  }
  return voxels;
}

void ToSemanticObjectMsg(const ObjectInstance& instance, asu_msgs::SemanticObject* msg) {
  msg->id = instance.id;
  msg->class_id = instance.class_id;
  msg->class_name = ClassName(instance.class_id);
  msg->confidence = instance.confidence;
  msg->num_voxels = static_cast<std::uint32_t>(instance.num_voxels);
  msg->box_min_m = PointMsg(instance.box_map_m.min());
  msg->box_max_m = PointMsg(instance.box_map_m.max());
  msg->centroid_m = PointMsg(instance.centroid_map_m);
}

void ToSemanticObjectsMsg(const ObjectUpdate& update, const std::vector<ObjectId>& extra_removed,
                          const std_msgs::Header& header, asu_msgs::SemanticObjects* msg) {
  msg->header = header;
  msg->objects.resize(update.instances.size());
  for (std::size_t i = 0; i < update.instances.size(); ++i)
    ToSemanticObjectMsg(update.instances[i], &msg->objects[i]);
  msg->removed_ids = RemovedIds(update, extra_removed);
}

void ToObjectMarkers(const ObjectUpdate& update, const std::vector<ObjectId>& extra_removed,
                     const std_msgs::Header& header, visualization_msgs::MarkerArray* markers) {
  using visualization_msgs::Marker;
  markers->markers.clear();
  for (const ObjectId id : RemovedIds(update, extra_removed)) {
    for (const char* ns : {kObjectBoxNamespace, kObjectLabelNamespace}) {
      Marker m = BaseMarker(header, ns, id);
      m.action = Marker::DELETE;
      markers->markers.push_back(m);
    }
  }
  for (const ObjectInstance& o : update.instances) {
    const auto& rgb = ClassInfoOf(o.class_id).rgb;
    Marker box = BaseMarker(header, kObjectBoxNamespace, o.id);
    box.type = Marker::CUBE;
    box.action = Marker::ADD;
    const Eigen::Vector3d centre = o.box_map_m.center(), size = o.box_map_m.sizes();
    box.pose.position = PointMsg(centre);
    box.scale.x = size.x();
    box.scale.y = size.y();
    box.scale.z = size.z();
    box.color.r = rgb[0] / 255.0f;
    box.color.g = rgb[1] / 255.0f;
    box.color.b = rgb[2] / 255.0f;
    box.color.a = 0.5f;
    markers->markers.push_back(box);

    Marker text = BaseMarker(header, kObjectLabelNamespace, o.id);
    text.type = Marker::TEXT_VIEW_FACING;
    text.action = Marker::ADD;
    text.pose.position =
        PointMsg(Eigen::Vector3d(centre.x(), centre.y(), o.box_map_m.max().z() + 0.1));
    text.scale.z = 0.15;  // text height, m
    text.color.r = text.color.g = text.color.b = text.color.a = 1.0f;
    char label[64];
    std::snprintf(label, sizeof(label), "%s %.2f", ClassName(o.class_id), o.confidence);
    text.text = label;
    markers->markers.push_back(text);
  }
}

}  // namespace asu::semantic
