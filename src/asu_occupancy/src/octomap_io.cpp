#include "asu_occupancy/octomap_io.h"

#include <cmath>
#include <sstream>

namespace asu::occupancy {
namespace {

// Walks the stream's structure as OccupancyOcTreeBase::readBinaryNode reads it (two bytes per
// inner node, two bits per child: 01 occupied leaf, 10 free leaf, 11 inner node) and says
// whether it ends exactly at the end of the data within the tree's depth. readBinaryNode itself
// checks neither and recurses without bound on garbage.
bool WellFormedNode(const std::vector<signed char>& data, int depth, std::size_t* pos) {
  if (*pos + 2 > data.size()) return false;
  const unsigned bits = static_cast<unsigned char>(data[*pos]) |
                        (static_cast<unsigned>(static_cast<unsigned char>(data[*pos + 1])) << 8);
  *pos += 2;
  for (int child = 0; child < 8; ++child) {
    if (((bits >> (2 * child)) & 3) != 3) continue;
    if (depth + 1 >= 16) return false;  // nodes at the last level have no children
    if (!WellFormedNode(data, depth + 1, pos)) return false;
  }
  return true;
}

}  // namespace

std::vector<signed char> SerializeBinary(const octomap::OcTree& tree) {
  std::stringstream stream(std::ios::out | std::ios::binary);
  tree.writeBinaryData(stream);
  const std::string bytes = stream.str();
  return std::vector<signed char>(bytes.begin(), bytes.end());
}

Status DeserializeBinary(const std::vector<signed char>& data, double resolution_m,
                         std::unique_ptr<octomap::OcTree>* tree) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    return Status::Error("octomap resolution must be positive");
  }
  auto out = std::make_unique<octomap::OcTree>(resolution_m);
  if (!data.empty()) {
    std::size_t pos = 0;
    if (!WellFormedNode(data, 0, &pos) || pos != data.size()) {
      return Status::Error("malformed octomap binary stream");
    }
    std::stringstream stream(std::string(data.begin(), data.end()),
                             std::ios::in | std::ios::binary);
    out->readBinaryData(stream);
  }
  *tree = std::move(out);
  return Status::Ok();
}

Status SaveBinaryFile(const octomap::OcTree& tree, const std::string& path) {
  if (path.empty()) return Status::Error("empty file path");
  if (!tree.writeBinaryConst(path)) return Status::Error("could not write " + path);
  return Status::Ok();
}

}  // namespace asu::occupancy
