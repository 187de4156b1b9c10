// Conversions between ROS messages and the fusion core, as free functions. Image conversions
// return a Status naming what is wrong (encoding, size, step), so that the node can drop and
// count the frame.
#pragma once

#include <asu_msgs/TsdfBlock.h>
#include <asu_msgs/TsdfBlocks.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/Marker.h>

#include <cstdint>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_fusion/mesh.h"
#include "asu_fusion/tsdf_volume.h"

namespace asu::fusion {

// Depth images: asu_ros_common/ros/depth_image_conversions.h (the decoder of every node).
// Colour: rgb8 or bgr8, returned as R G B per pixel; any other encoding is an error.
Status ColorFromImageMsg(const sensor_msgs::Image& msg, std::vector<std::uint8_t>* rgb);
// camera_info and transforms: asu_ros_common/ros/conversions.h.

void ToTsdfBlockMsg(const TsdfBlock& block, asu_msgs::TsdfBlock* msg);
// The message's arrays must hold block_size^3 voxels; otherwise an error and *block is unchanged.
Status FromTsdfBlockMsg(const asu_msgs::TsdfBlock& msg, int block_size_voxels, TsdfBlock* block);
// The listed blocks of the volume (absent ones are skipped).
void ToTsdfBlocksMsg(const TsdfVolume& volume, const std::vector<BlockIndex>& blocks,
                     bool full_volume, std::uint64_t integration_count,
                     const std_msgs::Header& header, asu_msgs::TsdfBlocks* msg);

// A coloured TRIANGLE_LIST marker (three points per triangle) in header.frame_id.
void ToMeshMarker(const TriangleMesh& mesh, const std_msgs::Header& header,
                  visualization_msgs::Marker* marker);
// The mesh vertices as xyz + rgb points (PCL PointXYZRGB through pcl_conversions).
void ToSurfaceCloudMsg(const TriangleMesh& mesh, const std_msgs::Header& header,
                       sensor_msgs::PointCloud2* msg);

}  // namespace asu::fusion
