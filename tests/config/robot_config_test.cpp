#include <gtest/gtest.h>

#include "saferpath/config_schemas.h"
#include "saferpath/config_validation.h"
#include "saferpath/robot_description.h"

namespace saferpath {
namespace {

RobotDescription load_robot(const std::string& name) {
  const std::string path = std::string(SAFERPATH_SOURCE_DIR) + "/configs/robots/" + name + ".yaml";
  const Parameters p = ParameterValidator(nullptr).validate_or_throw(ConfigLoader().load_file(path), robot_schema());
  return RobotDescription::from_parameters(p);
}

TEST(RobotConfigs, TurtlebotMatchesTheOfficialDataConfig) {
  const RobotDescription r = load_robot("turtlebot3");
  const auto& k = r.camera.intrinsics();
  EXPECT_EQ(r.name, "turtlebot3");
  EXPECT_DOUBLE_EQ(k.fx, 51.3);
  EXPECT_DOUBLE_EQ(k.fy, 91.1);
  EXPECT_DOUBLE_EQ(k.cx, 48.3);
  EXPECT_DOUBLE_EQ(k.cy, 48.5);
  EXPECT_DOUBLE_EQ(r.camera.mount().height, 0.5);
  EXPECT_DOUBLE_EQ(r.width, 0.3);
  EXPECT_EQ(k.width, 96);
}

TEST(RobotConfigs, Go2MatchesTheOfficialDataConfig) {
  const RobotDescription r = load_robot("go2");
  const auto& k = r.camera.intrinsics();
  EXPECT_DOUBLE_EQ(k.fx, 58.3434);
  EXPECT_DOUBLE_EQ(k.cy, 47.4069);
  EXPECT_DOUBLE_EQ(k.distortion[0], -0.043);
  EXPECT_DOUBLE_EQ(k.distortion[3], -0.0016);
  EXPECT_DOUBLE_EQ(r.camera.mount().x_offset, 0.08);
  EXPECT_DOUBLE_EQ(r.camera.mount().pitch, 0.1745);
  EXPECT_DOUBLE_EQ(r.width, 0.4);
  EXPECT_EQ(r.footprint.shape, Footprint::Shape::kRectangle);
  EXPECT_NEAR(r.footprint.circumscribed_radius(), 0.5 * std::hypot(0.7, 0.4), 1e-12);
}

}  // namespace
}  // namespace saferpath
