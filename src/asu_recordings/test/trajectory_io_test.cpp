#include "asu_recordings/trajectory_io.h"

#include <gtest/gtest.h>

#include "test_dir.h"

namespace asu::recordings {
namespace {

using testing::TempDir;
using testing::WriteText;

Isometry3d SomePose(double a) {
  return MakeIsometryRpy(Vector3d(1.0 + a, -2.0, 0.5 * a), 0.1 * a, -0.2, 0.3 + a);
}

void ExpectNear(const Isometry3d& a, const Isometry3d& b, double tol) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol);
  EXPECT_LT((a.linear() - b.linear()).cwiseAbs().maxCoeff(), tol);
}

TEST(TumTrajectory, RoundTripSortsAndSkipsComments) {
  TempDir dir;
  const std::vector<StampedPose> poses = {{2.0, SomePose(1.0)}, {1.0, SomePose(0.0)}};
  ASSERT_TRUE(WriteTumTrajectory(dir / "gt.txt", poses).ok());
  std::vector<StampedPose> read;
  ASSERT_TRUE(ReadTumTrajectory(dir / "gt.txt", &read).ok());
  ASSERT_EQ(read.size(), 2u);
  EXPECT_DOUBLE_EQ(read[0].stamp_s, 1.0);
  ExpectNear(read[0].T_world_camera, SomePose(0.0), 1e-7);
  ExpectNear(read[1].T_world_camera, SomePose(1.0), 1e-7);
}

TEST(TumTrajectory, MalformedLineNamesFileAndLine) {
  TempDir dir;
  WriteText(dir / "gt.txt", "# comment\n1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0\n");
  std::vector<StampedPose> read;
  const Status s = ReadTumTrajectory(dir / "gt.txt", &read);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(dir / "gt.txt:3"), std::string::npos) << s.message();
  WriteText(dir / "gt.txt", "1.0 0 0 0 0 0 0 0\n");
  EXPECT_FALSE(ReadTumTrajectory(dir / "gt.txt", &read).ok());
  const Status missing = ReadTumTrajectory(dir / "none.txt", &read);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("none.txt"), std::string::npos);
}

TEST(TumTrajectory, InterpolatesBetweenSamplesOnly) {
  const Isometry3d a = MakeIsometryRpy(Vector3d(0, 0, 0), 0, 0, 0);
  const Isometry3d b = MakeIsometryRpy(Vector3d(1, 2, 3), 0, 0, 1.0);
  const std::vector<StampedPose> poses = {{10.0, a}, {10.1, b}, {11.0, a}};
  Isometry3d T;
  ASSERT_TRUE(InterpolatePose(poses, 10.025, 0.2, &T));
  EXPECT_NEAR(T.translation().x(), 0.25, 1e-9);
  EXPECT_NEAR(T.translation().z(), 0.75, 1e-9);
  EXPECT_NEAR(YawOf(T), 0.25, 1e-9);
  ASSERT_TRUE(InterpolatePose(poses, 10.1, 0.2, &T));
  EXPECT_NEAR(T.translation().y(), 2.0, 1e-12);
  EXPECT_FALSE(InterpolatePose(poses, 9.99, 0.2, &T));   // before the first sample
  EXPECT_FALSE(InterpolatePose(poses, 10.5, 0.2, &T));   // in a 0.9 s gap
  EXPECT_FALSE(InterpolatePose(poses, 11.01, 0.2, &T));  // after the last
}

TEST(TumFileList, ParsesAndRejectsExtraColumns) {
  TempDir dir;
  WriteText(dir / "rgb.txt", "# color images\n2.5 rgb/2.5.png\n1.5 rgb/1.5.png\n");
  std::vector<StampedFile> files;
  ASSERT_TRUE(ReadTumFileList(dir / "rgb.txt", &files).ok());
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].path, "rgb/1.5.png");
  WriteText(dir / "rgb.txt", "1.5 rgb/1.5.png extra\n");
  const Status s = ReadTumFileList(dir / "rgb.txt", &files);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("rgb.txt:1"), std::string::npos) << s.message();
}

TEST(TrajectoryLog, RoundTripAndDamage) {
  TempDir dir;
  const std::vector<IndexedPose> poses = {
      {0, SomePose(0.0)}, {1, SomePose(0.5)}, {3, SomePose(1.0)}};
  ASSERT_TRUE(WriteTrajectoryLog(dir / "trajectory.log", poses).ok());
  std::vector<IndexedPose> read;
  ASSERT_TRUE(ReadTrajectoryLog(dir / "trajectory.log", &read).ok());
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[2].frame, 3);
  ExpectNear(read[1].T_world_camera, SomePose(0.5), 1e-9);

  // A block cut short: the error names the file and the line.
  WriteText(dir / "t.log", "0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 1 2\n1 0 0 0\n0 1 0\n");
  Status s = ReadTrajectoryLog(dir / "t.log", &read);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(dir / "t.log:8"), std::string::npos) << s.message();
  WriteText(dir / "t.log", "0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n");
  s = ReadTrajectoryLog(dir / "t.log", &read);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("ends inside"), std::string::npos) << s.message();
  // Not a rotation.
  WriteText(dir / "t.log", "0 0 1\n2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  EXPECT_FALSE(ReadTrajectoryLog(dir / "t.log", &read).ok());
}

TEST(PoseMatrixFile, RoundTripAndTruncation) {
  TempDir dir;
  ASSERT_TRUE(WritePoseMatrixFile(dir / "p.txt", SomePose(0.3)).ok());
  Isometry3d T;
  ASSERT_TRUE(ReadPoseMatrixFile(dir / "p.txt", &T).ok());
  ExpectNear(T, SomePose(0.3), 1e-9);
  WriteText(dir / "p.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n");
  const Status s = ReadPoseMatrixFile(dir / "p.txt", &T);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(dir / "p.txt"), std::string::npos) << s.message();
  WriteText(dir / "p.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0\n");
  EXPECT_FALSE(ReadPoseMatrixFile(dir / "p.txt", &T).ok());
}

}  // namespace
}  // namespace asu::recordings
