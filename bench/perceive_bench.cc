// Perception benchmarks on a rendered stereo pair of the pick-and-place scene
// (seed 7), with the committed calibration:
//   BM_Perceive                 autograsp's stage: HSV blobs of 3 colours in both
//                               images, point rectification + eq. 5, box fit
//   BM_PerceiveNoBoxFit         the same without the box fit (the paper's output)
//   BM_PerceiveFullImageBaseline the paper's pipeline as written: remap both whole
//                               images, then per colour HSV + opening + closing +
//                               contours on the whole image, then eq. 5 (the baseline)
// One thread (OpenCV threads = 1), as eval measures.
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/camera/threads.h"
#include "autograsp/perception/color/color_blob.h"
#include "autograsp/perception/color/stereo_box_locator.h"
#include "autograsp/perception/stereo/stereo.h"
#include "autograsp/sim/sim_world.h"
#include "autograsp/world/object_library.h"

namespace ag = autograsp;

namespace {

struct Fixture {
  ag::robot::CameraImage img1, img2;
  ag::perception::StereoCalibration cal;
  ag::world::ObjectLibrary lib;
  std::vector<ag::perception::ColorBlobOptions> options;
  std::vector<ag::perception::StereoBoxItem> items;
};

const Fixture& Get() {
  static const Fixture f = [] {
    ag::perception::SetImageThreads(1);
    Fixture f;
    const std::string root = AUTOGRASP_SOURCE_DIR;
    ag::sim::SimOptions so;
    so.scene_path = root + "/models/scenes/pick_place.json";
    so.seed = 7;
    auto w = ag::sim::SimWorld::Create(so);
    if (!w.ok()) throw std::runtime_error(w.status().ToString());
    f.img1 = (*w)->camera("head_camera").Capture(false).value();
    f.img2 = (*w)->camera("left_hand_camera").Capture(false).value();
    f.cal = ag::perception::LoadStereoCalibration(root + "/data/calibration/stereo.yml").value();
    f.lib = ag::world::LoadObjectLibrary(root + "/models/objects/pick_place_items.json").value();
    for (const auto& it : f.lib.items) {
      ag::perception::ColorBlobOptions o;
      o.range = ag::perception::DefaultRangeForColor(it.color).value();
      f.options.push_back(o);
      f.items.push_back({it.name, o.range, it.size_m});
    }
    return f;
  }();
  return f;
}

/// The Perceive action's stage: blobs, eq. 5, occlusion check, box fit.
void BM_Perceive(benchmark::State& state) {
  const Fixture& f = Get();
  for (auto _ : state) {
    benchmark::DoNotOptimize(ag::perception::LocateStereoBoxes(f.cal, f.img1, f.img2, f.items));
  }
}

/// The paper's output: blobs and the triangulated centroids, no box fit.
void BM_PerceiveNoBoxFit(benchmark::State& state) {
  const Fixture& f = Get();
  ag::perception::TriangulationOptions tri;
  tri.max_epipolar_error_px = 1e9;
  for (auto _ : state) {
    auto b1 = ag::perception::FindLargestColorBlobs(f.img1, f.options);
    auto b2 = ag::perception::FindLargestColorBlobs(f.img2, f.options);
    for (size_t i = 0; i < f.options.size(); ++i) {
      benchmark::DoNotOptimize(
          ag::perception::TriangulateRectified(f.cal, b1[i]->centroid_px, b2[i]->centroid_px, tri));
    }
  }
}

void BM_PerceiveFullImageBaseline(benchmark::State& state) {
  const Fixture& f = Get();
  const cv::Size size(f.img1.width, f.img1.height);
  auto mat = [](const auto& m) {
    cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
    for (int r = 0; r < m.rows(); ++r)
      for (int c = 0; c < m.cols(); ++c) out.at<double>(r, c) = m(r, c);
    return out;
  };
  cv::Mat m1x, m1y, m2x, m2y;
  cv::initUndistortRectifyMap(mat(f.cal.cam1.K), mat(f.cal.cam1.dist), mat(f.cal.R1), mat(f.cal.P1),
                              size, CV_16SC2, m1x, m1y);
  cv::initUndistortRectifyMap(mat(f.cal.cam2.K), mat(f.cal.cam2.dist), mat(f.cal.R2), mat(f.cal.P2),
                              size, CV_16SC2, m2x, m2y);
  const cv::Mat Q = mat(f.cal.Q);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
  cv::Mat raw1(size, CV_8UC3, const_cast<uint8_t*>(f.img1.rgb.data()));
  cv::Mat raw2(size, CV_8UC3, const_cast<uint8_t*>(f.img2.rgb.data()));
  for (auto _ : state) {
    cv::Mat r1, r2, hsv1, hsv2;
    cv::remap(raw1, r1, m1x, m1y, cv::INTER_LINEAR);
    cv::remap(raw2, r2, m2x, m2y, cv::INTER_LINEAR);
    cv::cvtColor(r1, hsv1, cv::COLOR_RGB2HSV);
    cv::cvtColor(r2, hsv2, cv::COLOR_RGB2HSV);
    for (const auto& o : f.options) {
      cv::Point2d c[2];
      const cv::Mat* hsv[2] = {&hsv1, &hsv2};
      for (int k = 0; k < 2; ++k) {
        cv::Mat mask, m2;
        if (o.range.h_lo > o.range.h_hi) {
          cv::inRange(*hsv[k], cv::Scalar(o.range.h_lo, o.range.s_min, o.range.v_min),
                      cv::Scalar(180, 255, 255), mask);
          cv::inRange(*hsv[k], cv::Scalar(0, o.range.s_min, o.range.v_min),
                      cv::Scalar(o.range.h_hi, 255, 255), m2);
          mask |= m2;
        } else {
          cv::inRange(*hsv[k], cv::Scalar(o.range.h_lo, o.range.s_min, o.range.v_min),
                      cv::Scalar(o.range.h_hi, 255, 255), mask);
        }
        cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
        cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, kernel);
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
        double best = -1;
        for (const auto& ct : contours) {
          const cv::Moments mo = cv::moments(ct);
          if (mo.m00 > best) {
            best = mo.m00;
            c[k] = {mo.m10 / mo.m00, mo.m01 / mo.m00};
          }
        }
      }
      std::vector<cv::Point3d> in{{c[0].x, c[0].y, c[0].x - c[1].x}}, out;
      cv::perspectiveTransform(in, out, Q);
      benchmark::DoNotOptimize(out);
    }
  }
}

}  // namespace

BENCHMARK(BM_Perceive)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerceiveNoBoxFit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerceiveFullImageBaseline)->Unit(benchmark::kMillisecond);
