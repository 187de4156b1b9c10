// OctoMap serialization: the binary stream of octomap_msgs' binaryMapToMsg (writeBinaryData:
// two bits per node, occupied / free / inner, i.e. the maximum-likelihood map) and .bt files
// (the same stream behind OctoMap's file header; Debian's octomap-tools read them).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "asu_core/status.h"

namespace asu::occupancy {

constexpr const char* kOcTreeTypeId = "OcTree";

// The tree's binary stream (OcTree::writeBinaryData), as bytes.
std::vector<signed char> SerializeBinary(const octomap::OcTree& tree);

// Reads such a stream into a new tree of the given resolution; a malformed stream is an error.
Status DeserializeBinary(const std::vector<signed char>& data, double resolution_m,
                         std::unique_ptr<octomap::OcTree>* tree);

// Writes a .bt file (OcTree::writeBinaryConst; the tree itself is not changed).
Status SaveBinaryFile(const octomap::OcTree& tree, const std::string& path);

}  // namespace asu::occupancy
