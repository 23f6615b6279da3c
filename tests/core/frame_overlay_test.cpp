#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "saferpath/frame_overlay.h"

namespace saferpath {
namespace {

CameraModel camera() {
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  return CameraModel(k, CameraModel::Mount{0.5, 0.0, 0.0, 0.3});
}

// A frame whose guidance runs straight ahead from 1 m to 3 m.
FrameReport straight_ahead() {
  FrameReport f;
  f.sequence = 7;
  f.guidance.trajectory = Trajectory::from_points({{1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}}, 0.5, Frame::kRobot);
  f.decision = Decision::track(f.guidance.trajectory, "refinement feasible");
  return f;
}

bool near_colour(const cv::Vec3b& got, const cv::Scalar& want, int tolerance) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(got[c] - static_cast<int>(want[c])) > tolerance) return false;
  return true;
}

TEST(FrameOverlay, SizeDependsOnlyOnTheCameraAndTheStyle) {
  const CameraModel cam = camera();
  const cv::Mat rgb(96, 96, CV_8UC3, cv::Scalar(100, 100, 100));
  const RobotDescription robot;
  const cv::Mat a = draw_frame_overlay(rgb, cam, robot, straight_ahead());
  EXPECT_EQ(a.type(), CV_8UC3);
  EXPECT_EQ(a.cols, 96 * 4 + 96 * 4);
  EXPECT_EQ(a.rows, 96 * 4 + 44);
  OverlayStyle small;
  small.camera_scale = 2;
  small.top_view_size = 100;
  small.draw_text = false;
  const cv::Mat b = draw_frame_overlay(rgb, cam, robot, FrameReport{}, small);
  EXPECT_EQ(b.cols, 192 + 100);
  EXPECT_EQ(b.rows, 192);
}

TEST(FrameOverlay, GuidanceIsDrawnWhereTheCameraSeesItsFloorPoints) {
  const CameraModel cam = camera();
  const cv::Mat rgb(96, 96, CV_8UC3, cv::Scalar(0, 0, 0));
  OverlayStyle style;
  style.draw_text = false;
  const cv::Mat img = draw_frame_overlay(rgb, cam, RobotDescription{}, straight_ahead(), style);
  // The floor point (2, 0) in the 4x camera panel.
  const Pixel p = *cam.project_ground({2.0, 0.0});
  const cv::Point camera_px(static_cast<int>(std::lround((p.u + 0.5) * 4 - 0.5)),
                            static_cast<int>(std::lround((p.v + 0.5) * 4 - 0.5)));
  EXPECT_TRUE(near_colour(img.at<cv::Vec3b>(camera_px), cv::Scalar(0, 220, 255), 40)) << img.at<cv::Vec3b>(camera_px);
  // In the top-down panel (x up, 3.5 m over 384 px, robot 0.5 m above the bottom): (2, 0) sits
  // on the centre column, (3.0 - 2.0) m below the top edge.
  const double ppm = 384 / 3.5;
  const cv::Point top_px(384 + 192, static_cast<int>(std::lround(1.0 * ppm)));
  EXPECT_TRUE(near_colour(img.at<cv::Vec3b>(top_px), cv::Scalar(0, 220, 255), 60)) << img.at<cv::Vec3b>(top_px);
  // Without a field the top-down panel's background is grey, not a score colour.
  EXPECT_TRUE(near_colour(img.at<cv::Vec3b>(cv::Point(384 + 20, 20)), cv::Scalar(40, 40, 40), 1));
}

TEST(FrameOverlay, FieldColoursTheTopViewAndFailedFramesStillDraw) {
  const CameraModel cam = camera();
  const cv::Mat rgb(96, 96, CV_8UC3, cv::Scalar(10, 20, 30));
  FrameReport f = straight_ahead();
  f.field = std::make_shared<UniformScoreField>(-1.0);
  OverlayStyle style;
  style.draw_text = false;
  const cv::Mat img = draw_frame_overlay(rgb, cam, RobotDescription{}, f, style);
  EXPECT_EQ(img.at<cv::Vec3b>(cv::Point(384 + 20, 20)), score_colour(-1.0));
  FrameReport failed;
  failed.stage_failed = true;
  failed.failure = "mapper: threw";
  failed.guidance.status = Guidance::Status::kFailed;
  EXPECT_NO_THROW(draw_frame_overlay(rgb, cam, RobotDescription{}, failed));
  EXPECT_THROW(draw_frame_overlay(cv::Mat(48, 48, CV_8UC3), cam, RobotDescription{}, failed), std::invalid_argument);
  EXPECT_THROW(draw_frame_overlay(cv::Mat(96, 96, CV_8UC1), cam, RobotDescription{}, failed), std::invalid_argument);
}

TEST(FrameOverlay, ScoreColoursSeparateFreeBoundaryAndObstacle) {
  // Free: green grows with clearance; obstacle: red grows with depth; boundary dark.
  EXPECT_GT(score_colour(-1.0)[1], score_colour(-0.5)[1]);
  EXPECT_GT(score_colour(-0.5)[1], score_colour(0.0)[1]);
  EXPECT_GT(score_colour(1.0)[2], score_colour(0.5)[2]);
  EXPECT_GT(score_colour(0.5)[2], score_colour(0.0)[2]);
  EXPECT_LT(score_colour(-1.0)[2], 60);
  EXPECT_LT(score_colour(1.0)[1], 10);
  EXPECT_EQ(score_colour(std::nan("")), cv::Vec3b(255, 0, 255));
}

}  // namespace
}  // namespace saferpath
