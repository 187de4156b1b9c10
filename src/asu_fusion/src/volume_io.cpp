#include "asu_fusion/volume_io.h"

#include <cmath>
#include <cstring>

#include "asu_fusion/binary_io.h"

namespace asu::fusion {
namespace {

constexpr char kMagic[8] = {'A', 'S', 'U', 'T', 'S', 'D', 'F', '\n'};

std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", v);
  return buffer;
}

}  // namespace

Status SaveVolume(const TsdfVolume& volume, const std::string& path) {
  BinaryFileWriter out(path);
  if (!out.openStatus().ok()) return out.openStatus();
  const TsdfConfig& c = volume.config();
  out.bytes(kMagic, sizeof(kMagic));
  out.value(kVolumeFormatVersion);
  out.value(c.voxel_size_m);
  out.value(static_cast<std::uint32_t>(c.block_size_voxels));
  out.value(c.truncation_distance_m);
  out.value(c.max_weight);
  out.value(static_cast<std::uint64_t>(volume.numBlocks()));
  for (const BlockIndex& index : volume.blockIndices()) {
    const TsdfBlock& b = *volume.findBlock(index);
    const std::int32_t xyz[3] = {index.x(), index.y(), index.z()};
    out.bytes(xyz, sizeof(xyz));
    out.bytes(b.tsdf_m.data(), b.tsdf_m.size() * sizeof(float));
    out.bytes(b.weight.data(), b.weight.size() * sizeof(float));
    out.bytes(b.rgb.data(), b.rgb.size());
  }
  out.value(out.hash());
  if (Status s = out.commit(); !s.ok()) return Status::Error("saving volume: " + s.message());
  return Status::Ok();
}

namespace {

// Reads and checks the header; the reader is left at the first block.
Status ReadHeader(BinaryFileReader* in, const std::string& path, VolumeFileInfo* info) {
  if (!in->openStatus().ok()) return in->openStatus();
  auto error = [&path](const std::string& what) {
    return Status::Error("volume file '" + path + "': " + what);
  };
  char magic[8];
  if (!in->bytes(magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(magic)) != 0) {
    return error("not an ASU TSDF volume (bad magic)");
  }
  if (!in->value(&info->version)) return error("truncated in the header");
  if (info->version != kVolumeFormatVersion) {
    return error("format version " + std::to_string(info->version) +
                 " is not supported (this build reads " + std::to_string(kVolumeFormatVersion) +
                 ")");
  }
  std::uint32_t block_size = 0;
  if (!in->value(&info->voxel_size_m) || !in->value(&block_size) ||
      !in->value(&info->truncation_distance_m) || !in->value(&info->max_weight) ||
      !in->value(&info->num_blocks)) {
    return error("truncated in the header");
  }
  if (block_size < 2 || block_size > 32 || !(info->voxel_size_m > 0.0) ||
      !std::isfinite(info->voxel_size_m)) {
    return error("invalid voxel size or block size in the header");
  }
  info->block_size_voxels = static_cast<int>(block_size);
  if (!(info->truncation_distance_m > 0.0) || !(info->max_weight >= 1.0) ||
      !std::isfinite(info->truncation_distance_m) || !std::isfinite(info->max_weight)) {
    return error("invalid truncation distance or maximum weight in the header");
  }
  return Status::Ok();
}

}  // namespace

Status ReadVolumeHeader(const std::string& path, VolumeFileInfo* info) {
  BinaryFileReader in(path);
  return ReadHeader(&in, path, info);
}

Status LoadVolume(const std::string& path, TsdfVolume* volume) {
  BinaryFileReader in(path);
  VolumeFileInfo info;
  if (Status s = ReadHeader(&in, path, &info); !s.ok()) return s;
  auto error = [&path](const std::string& what) {
    return Status::Error("volume file '" + path + "': " + what);
  };
  const TsdfConfig& config = volume->config();
  if (info.voxel_size_m != config.voxel_size_m ||
      info.block_size_voxels != config.block_size_voxels) {
    return error("voxel size " + Num(info.voxel_size_m) + " m and block size " +
                 std::to_string(info.block_size_voxels) + " differ from this volume's " +
                 Num(config.voxel_size_m) + " m and " + std::to_string(config.block_size_voxels));
  }
  const std::uint64_t num_blocks = info.num_blocks;
  if (num_blocks > config.max_blocks) {
    return error(std::to_string(num_blocks) + " blocks exceed max_blocks (" +
                 std::to_string(config.max_blocks) + ")");
  }
  const std::uint64_t block_size = static_cast<std::uint64_t>(info.block_size_voxels);
  const std::uint64_t n = static_cast<std::uint64_t>(block_size) * block_size * block_size;
  const std::uint64_t block_bytes = 12 + n * (4 + 4 + 3);
  const std::uint64_t expected = in.offset() + num_blocks * block_bytes + 8;
  if (in.size() < expected) {
    return error("truncated: " + std::to_string(num_blocks) + " blocks need " +
                 std::to_string(expected) + " bytes, the file has " + std::to_string(in.size()));
  }
  if (in.size() > expected) {
    return error(std::to_string(in.size() - expected) + " unexpected bytes after the last block");
  }
  TsdfVolume loaded(config);
  for (std::uint64_t i = 0; i < num_blocks; ++i) {
    std::int32_t xyz[3];
    if (!in.bytes(xyz, sizeof(xyz))) return error("read error in block " + std::to_string(i));
    const BlockIndex index(xyz[0], xyz[1], xyz[2]);
    bool created = false;
    TsdfBlock* b = loaded.allocateBlock(index, &created);
    if (!created) {
      return error("block " + std::to_string(i) + " repeats index (" + std::to_string(xyz[0]) +
                   ", " + std::to_string(xyz[1]) + ", " + std::to_string(xyz[2]) + ")");
    }
    if (!in.bytes(b->tsdf_m.data(), n * sizeof(float)) ||
        !in.bytes(b->weight.data(), n * sizeof(float)) || !in.bytes(b->rgb.data(), 3 * n)) {
      return error("read error in block " + std::to_string(i));
    }
  }
  const std::uint64_t computed = in.hash();
  std::uint64_t stored = 0;
  if (!in.value(&stored)) return error("truncated before the checksum");
  if (stored != computed) return error("checksum mismatch (the file is corrupt)");
  // Values are checked once the bytes are known to be what was saved: an error here means the
  // writer itself stored bad values.
  for (const auto& entry : loaded.blocks()) {
    const TsdfBlock& b = *entry.second;
    for (std::uint64_t v = 0; v < n; ++v) {
      if (!std::isfinite(b.tsdf_m[v]) || !(b.weight[v] >= 0.0f) || !std::isfinite(b.weight[v])) {
        return error("block (" + std::to_string(b.index.x()) + ", " + std::to_string(b.index.y()) +
                     ", " + std::to_string(b.index.z()) + ") voxel " + std::to_string(v) +
                     " has a non-finite distance or an invalid weight");
      }
    }
  }
  volume->swap(loaded);
  return Status::Ok();
}

}  // namespace asu::fusion
