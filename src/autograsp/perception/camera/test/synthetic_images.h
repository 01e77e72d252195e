#pragma once
/// Test-only generators of synthetic images with known answers: noisy
/// neutral backgrounds, filled coloured shapes, and chessboards projected
/// through a known pinhole camera.
#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception::testing {

/// Writable OpenCV view of an image's RGB buffer.
inline cv::Mat View(robot::CameraImage* im) {
  return cv::Mat(im->height, im->width, CV_8UC3, im->rgb.data());
}

/// A uniform grey image.
inline robot::CameraImage Gray(int w, int h, int level = 128, const std::string& name = "cam") {
  robot::CameraImage im;
  im.camera = name;
  im.width = w;
  im.height = h;
  im.rgb.assign(static_cast<size_t>(w) * h * 3, static_cast<uint8_t>(level));
  return im;
}

/// Adds independent Gaussian noise (sigma, 8-bit levels) to every channel.
inline void AddNoise(robot::CameraImage* im, double sigma, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, sigma);
  for (uint8_t& b : im->rgb) b = cv::saturate_cast<uint8_t>(b + n(rng));
}

/// Paints the w x h rectangle centred at c (px), its w side at `angle_rad`
/// from +u towards +v, in colour rgb, anti-aliased: each pixel is blended
/// with its coverage, estimated from ss x ss point samples (ss = 1: plain
/// point sampling at the pixel centre, a hard edge).
inline void FillRotatedRect(robot::CameraImage* im, const Eigen::Vector2d& c, double w, double h,
                            double angle_rad, const cv::Scalar& rgb, int ss = 8) {
  const Eigen::Vector2d a(std::cos(angle_rad), std::sin(angle_rad));
  const Eigen::Vector2d b(-std::sin(angle_rad), std::cos(angle_rad));
  const double r = 0.5 * std::hypot(w, h) + 1;
  const int u0 = std::max(0, static_cast<int>(std::floor(c.x() - r)));
  const int u1 = std::min(im->width - 1, static_cast<int>(std::ceil(c.x() + r)));
  const int v0 = std::max(0, static_cast<int>(std::floor(c.y() - r)));
  const int v1 = std::min(im->height - 1, static_cast<int>(std::ceil(c.y() + r)));
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      int hits = 0;
      for (int i = 0; i < ss; ++i) {
        for (int j = 0; j < ss; ++j) {
          const Eigen::Vector2d d =
              Eigen::Vector2d(u + (j + 0.5) / ss - 0.5, v + (i + 0.5) / ss - 0.5) - c;
          hits += std::abs(d.dot(a)) <= 0.5 * w && std::abs(d.dot(b)) <= 0.5 * h;
        }
      }
      if (hits == 0) continue;
      const double cov = static_cast<double>(hits) / (ss * ss);
      uint8_t* px = &im->rgb[(static_cast<size_t>(v) * im->width + u) * 3];
      for (int k = 0; k < 3; ++k)
        px[k] = static_cast<uint8_t>(std::lround(cov * rgb[k] + (1 - cov) * px[k]));
    }
  }
}

/// A pinhole camera matrix.
inline Eigen::Matrix3d MakeK(double f, double cx, double cy) {
  Eigen::Matrix3d K;
  K << f, 0, cx, 0, f, cy, 0, 0, 1;
  return K;
}

/// Projects p_C (m, optical frame) through K (no distortion), px.
inline Eigen::Vector2d Project(const Eigen::Matrix3d& K, const Eigen::Vector3d& p_C) {
  const Eigen::Vector3d h = K * p_C;
  return h.head<2>() / h.z();
}

/// The board's outline in its frame P including a one-square white margin
/// around the outer squares, m.
inline std::vector<Eigen::Vector3d> BoardOutline(const ChessboardSpec& s) {
  const double x0 = -2 * s.square_m, y0 = -2 * s.square_m;
  const double x1 = (s.cols + 1) * s.square_m, y1 = (s.rows + 1) * s.square_m;
  return {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
}

/// True if the whole board (with margin) projects inside the image with
/// `margin_px` to spare and lies in front of the camera.
inline bool BoardVisible(const Eigen::Matrix3d& K, int w, int h, const Pose& X_CP,
                         const ChessboardSpec& s, double margin_px = 8) {
  for (const Eigen::Vector3d& p_P : BoardOutline(s)) {
    const Eigen::Vector3d p_C = X_CP * p_P;
    if (p_C.z() < 0.1) return false;
    const Eigen::Vector2d uv = Project(K, p_C);
    if (uv.x() < margin_px || uv.y() < margin_px || uv.x() > w - 1 - margin_px ||
        uv.y() > h - 1 - margin_px)
      return false;
  }
  return true;
}

/// Renders the chessboard at pose X_CP seen by an ideal pinhole K: a grey
/// background, the white board (with a one-square margin), black squares
/// (the square whose top-left corner is the board origin is white). Each
/// pixel averages ss x ss point samples mapped exactly onto the board plane
/// (inverse homography), so edges are anti-aliased without bias.
inline robot::CameraImage RenderBoard(const Eigen::Matrix3d& K, int w, int h, const Pose& X_CP,
                                      const ChessboardSpec& s, const std::string& name = "cam",
                                      int ss = 4) {
  Eigen::Matrix3d H;  // board (x, y, 1) -> homogeneous pixel
  H.col(0) = K * X_CP.linear().col(0);
  H.col(1) = K * X_CP.linear().col(1);
  H.col(2) = K * X_CP.translation();
  const Eigen::Matrix3d Hinv = H.inverse();
  const double q = s.square_m;
  const double x_lo = -2 * q, x_hi = (s.cols + 1) * q, y_lo = -2 * q, y_hi = (s.rows + 1) * q;
  auto level = [&](double u, double v) -> double {
    const Eigen::Vector3d b = Hinv * Eigen::Vector3d(u, v, 1);
    if (b.z() <= 0) return 90;  // ray misses the board plane in front of the camera
    const double x = b.x() / b.z(), y = b.y() / b.z();
    if (x < x_lo || x > x_hi || y < y_lo || y > y_hi) return 90;
    const int i = static_cast<int>(std::floor(x / q)), j = static_cast<int>(std::floor(y / q));
    const bool in_squares = i >= -1 && i < s.cols && j >= -1 && j < s.rows;
    return in_squares && ((i + j) & 1) ? 20 : 235;
  };
  robot::CameraImage im;
  im.camera = name;
  im.width = w;
  im.height = h;
  im.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      double sum = 0;
      for (int a = 0; a < ss; ++a)
        for (int c = 0; c < ss; ++c)
          sum += level(u + (c + 0.5) / ss - 0.5, v + (a + 0.5) / ss - 0.5);
      const uint8_t g = static_cast<uint8_t>(std::lround(sum / (ss * ss)));
      uint8_t* px = &im.rgb[(static_cast<size_t>(v) * w + u) * 3];
      px[0] = px[1] = px[2] = g;
    }
  }
  return im;
}

}  // namespace autograsp::perception::testing
