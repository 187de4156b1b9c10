#include "asu_planner/view_scoring_field.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asu::planner {
namespace {

TEST(VsfConfig, ValidateNamesTheField) {
  EXPECT_TRUE(VsfConfig().validate().ok());
  VsfConfig c;
  c.camera_height_m = 3.0;
  EXPECT_NE(c.validate().message().find("camera_height_m"), std::string::npos);
  c = VsfConfig();
  c.max_range_m = 0.4;
  EXPECT_NE(c.validate().message().find("max_range_m"), std::string::npos);
  c = VsfConfig();
  c.weights.alpha = -1;
  EXPECT_NE(c.validate().message().find("weights.alpha"), std::string::npos);
}

TEST(VsfConfig, ValidateRejectsImpossibleValues) {
  VsfConfig c;
  c.min_z_m = 3.0;  // above max_z_m
  EXPECT_NE(c.validate().message().find("min_z_m"), std::string::npos);
  c = VsfConfig();
  c.azimuth_step_rad = 0.0;
  EXPECT_NE(c.validate().message().find("azimuth_step_rad"), std::string::npos);
  c = VsfConfig();
  c.movement_sigma_m = std::nan("");
  EXPECT_NE(c.validate().message().find("movement_sigma_m"), std::string::npos);
  c = VsfConfig();
  c.elevation_rays = 0;
  EXPECT_NE(c.validate().message().find("elevation_rays"), std::string::npos);
}

TEST(MovementForm, NamesRoundTrip) {
  for (MovementForm f : {MovementForm::kMultiply, MovementForm::kDivide, MovementForm::kNone}) {
    MovementForm back;
    ASSERT_TRUE(MovementFormFromName(MovementFormName(f), &back));
    EXPECT_EQ(back, f);
  }
  EXPECT_STREQ(MovementFormName(MovementForm::kDivide), "divide");
  MovementForm unused;
  EXPECT_FALSE(MovementFormFromName("multiplied", &unused));
}

}  // namespace
}  // namespace asu::planner
