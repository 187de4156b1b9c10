// A recording written from the simulator's renderer (test-only: it links asu_sim; the player
// never does): a generated house, the seeded survey trajectory of the mapping benchmarks with the
// camera pitched down like a hand-held one, expressed in a "recording world" that is tilted and
// shifted against the simulator's map (so the floor is not at z = 0 and the player has to find
// it). Next to the layout's files: ground_truth.ply (the scene's labelled surface voxels in the
// simulator's map, asu_sim's SaveGroundTruthPly) and sim_sequence.txt (seed, T_world_map).
#pragma once

#include <cstdint>
#include <string>

#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_recordings/recording_reader.h"

namespace asu::recordings {

struct SimSequenceConfig {
  RecordingFormat format = RecordingFormat::kTum;
  std::string directory;
  std::uint32_t seed = 1;
  double floor_area_m2 = 40.0;
  int frames = 60;
  double step_m = 0.08;          // distance between frames
  double pitch_down_rad = 0.35;  // 20 deg
  std::string noise = "kinect";  // asu_sim's depth noise model name
  double frame_rate_hz = 30.0;   // TUM stamps
  // The recording's world against the simulator's map.
  Isometry3d T_world_map = MakeIsometryRpy(Vector3d(0.7, -1.3, 1.25), 0.35, -0.2, 0.8);
  bool write_ground_truth = true;
  Status validate() const;
};

// The poses written, frame by frame (T_world_camera = T_world_map * T_map_optical).
struct SimSequence {
  std::vector<Isometry3d> T_world_camera;
  std::vector<double> stamp_s;
};

Status WriteSimSequence(const SimSequenceConfig& config, SimSequence* written);

}  // namespace asu::recordings
