#pragma once
// What the orientation CNN's tests share: rectangle contours with a known angle
// and a fresh temporary directory per test process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cctype>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace autograsp::perception::testing {

/// The outer contour of a filled w x h px rectangle rotated by angle_deg (image
/// convention) about (cx, cy), as FindLargestColorBlob would return it.
inline std::vector<Eigen::Vector2i> RectangleContour(double w, double h, double angle_deg,
                                                     double cx = 100, double cy = 100) {
  cv::Mat mask = cv::Mat::zeros(200, 200, CV_8UC1);
  const cv::RotatedRect r(cv::Point2f(static_cast<float>(cx), static_cast<float>(cy)),
                          cv::Size2f(static_cast<float>(w), static_cast<float>(h)),
                          static_cast<float>(angle_deg));
  cv::Point2f p[4];
  r.points(p);
  std::vector<cv::Point> poly;
  for (const auto& q : p) poly.emplace_back(cvRound(q.x), cvRound(q.y));
  cv::fillConvexPoly(mask, poly, cv::Scalar(255));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<Eigen::Vector2i> out;
  for (const auto& q : contours.at(0)) out.emplace_back(q.x, q.y);
  return out;
}

// A fresh directory of this process and test: ctest runs every test (and each
// parameter of TrainingTest) as its own process, in parallel, so shared
// paths would race (one process's remove_all under another's weights file).
inline std::filesystem::path TempDir(const std::string& name) {
  std::string test = "test";
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    test = info->name();
    for (char& c : test) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
  }
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() /
      ("autograsp_orientation_cnn_test_" + std::to_string(::getpid()) + "_" + test + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace autograsp::perception::testing
