// The referee's score <-> referee_score_t (lcm_conversions.h); apart from the robot's own records
// because it exists only in simulation.
#include <string>

#include "asu_telemetry/lcm_conversions.h"

namespace asu::telemetry {

void ToLcm(const RefereeScore& in, std::int64_t utime, asu_lcm::referee_score_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->gt_voxels = in.gt_voxels;
  out->observed_voxels = in.observed_voxels;
  out->correct_voxels = in.correct_voxels;
  out->observed_fraction = in.observed_fraction;
  out->correct_fraction = in.correct_fraction;
  out->voxel_accuracy = in.voxel_accuracy;
  out->labelled_voxels = in.labelled_voxels;
  out->objects_total = in.objects_total;
  out->objects_identified = in.objects_identified;
  out->distance_m = in.distance_m;
  out->time_s = in.time_s;
  out->collisions = in.collisions;
}

Status FromLcm(const asu_lcm::referee_score_t& in, RefereeScore* out) {
  if (in.gt_voxels < 0 || in.observed_voxels < 0 || in.correct_voxels < 0 ||
      in.labelled_voxels < 0 || in.objects_total < 0 || in.objects_identified < 0 ||
      in.collisions < 0) {
    return Status::Error("referee_score_t: a negative count");
  }
  if (in.observed_voxels > in.gt_voxels || in.correct_voxels > in.observed_voxels ||
      in.objects_identified > in.objects_total) {
    return Status::Error("referee_score_t: " + std::to_string(in.correct_voxels) + " correct of " +
                         std::to_string(in.observed_voxels) + " observed of " +
                         std::to_string(in.gt_voxels) + " voxels, " +
                         std::to_string(in.objects_identified) + " of " +
                         std::to_string(in.objects_total) + " objects: not nested");
  }
  out->stamp_s = in.stamp_s;
  out->gt_voxels = in.gt_voxels;
  out->observed_voxels = in.observed_voxels;
  out->correct_voxels = in.correct_voxels;
  out->observed_fraction = in.observed_fraction;
  out->correct_fraction = in.correct_fraction;
  out->voxel_accuracy = in.voxel_accuracy;
  out->labelled_voxels = in.labelled_voxels;
  out->objects_total = in.objects_total;
  out->objects_identified = in.objects_identified;
  out->distance_m = in.distance_m;
  out->time_s = in.time_s;
  out->collisions = in.collisions;
  return Status::Ok();
}

}  // namespace asu::telemetry
