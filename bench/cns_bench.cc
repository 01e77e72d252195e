// CNS image and contour response benchmarks (paper 000 "Grab a Mug", Sec. II.C-D)
// on one 640x480 synthetic frame (shading, anti-aliased shapes, noise):
//   BM_CnsImage              autograsp's fast path (16-bit separated filters,
//                            float rsqrt, AVX2 when the CPU has it), int8 output
//   BM_CnsImageScalar        the same algorithm without SIMD (portable fallback)
//   BM_CnsImageReference     eq. 3 literally per pixel in double
//   BM_CnsImageOpenCV        the baseline: eq. 3 composed of OpenCV calls in float
//                            (Sobel x2, sepFilter2D x2, multiply, sqrt, divide,
//                            conversion to int8), one thread
//   BM_ContourResponse8x8    a 100-point contour at 8x8 shifts (items = shifts)
//   BM_ContourResponse16x16  the same at 16x16 shifts
//   BM_ContourResponseSingle the same contour at one shift per call
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/cns_response.h"

namespace ag = autograsp;
namespace perc = autograsp::perception;

namespace {

const perc::GrayImage& Frame() {
  static const perc::GrayImage g = [] {
    cv::Mat m(480, 640, CV_8UC1);
    for (int v = 0; v < m.rows; ++v) {
      for (int u = 0; u < m.cols; ++u)
        m.at<uint8_t>(v, u) = static_cast<uint8_t>(60 + u / 8 + v / 12);
    }
    cv::circle(m, {320, 240}, 40, cv::Scalar(200), cv::FILLED, cv::LINE_AA);
    cv::rectangle(m, {80, 60}, {220, 200}, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
    cv::ellipse(m, {500, 350}, {70, 40}, 30, 0, 360, cv::Scalar(150), cv::FILLED, cv::LINE_AA);
    cv::Mat noise(m.size(), CV_16SC1);
    cv::theRNG().state = 7;
    cv::randn(noise, 0, 3);
    cv::Mat m16;
    m.convertTo(m16, CV_16SC1);
    cv::Mat sum = m16 + noise;
    sum.convertTo(m, CV_8UC1);
    perc::GrayImage out;
    out.width = m.cols;
    out.height = m.rows;
    out.pixels.assign(m.data, m.data + m.total());
    return out;
  }();
  return g;
}

void BM_CnsImage(benchmark::State& state) {
  const perc::GrayImage& g = Frame();
  perc::CnsImage out;  // reused frame to frame, as a tracker would
  for (auto _ : state) {
    if (!perc::ComputeCnsImageInto(g, {}, &out).ok())
      state.SkipWithError("ComputeCnsImageInto failed");
    benchmark::DoNotOptimize(out.data.data());
  }
  state.SetItemsProcessed(state.iterations() * g.width * g.height);
  state.SetLabel(perc::CnsHaveAvx2() ? "avx2" : "scalar");
}
BENCHMARK(BM_CnsImage)->Unit(benchmark::kMicrosecond);

void BM_CnsImageScalar(benchmark::State& state) {
  const perc::GrayImage& g = Frame();
  perc::CnsOptions o;
  o.use_simd = false;
  perc::CnsImage out;
  for (auto _ : state) {
    if (!perc::ComputeCnsImageInto(g, o, &out).ok())
      state.SkipWithError("ComputeCnsImageInto failed");
    benchmark::DoNotOptimize(out.data.data());
  }
  state.SetItemsProcessed(state.iterations() * g.width * g.height);
}
BENCHMARK(BM_CnsImageScalar)->Unit(benchmark::kMicrosecond);

void BM_CnsImageReference(benchmark::State& state) {
  const perc::GrayImage& g = Frame();
  for (auto _ : state) {
    ag::Result<perc::CnsFloatImage> c = perc::ComputeCnsImageReference(g);
    benchmark::DoNotOptimize(c.value().cx.data());
  }
  state.SetItemsProcessed(state.iterations() * g.width * g.height);
}
BENCHMARK(BM_CnsImageReference)->Unit(benchmark::kMicrosecond);

// Eq. 3 with OpenCV: cx, cy = sqrt(2) Sobel / sqrt(16 W*X^2 - (W*X)^2 + 256), as int8.
// Temporaries persist across calls (no allocation per frame, like ComputeCnsImageInto).
void CnsOpenCV(const cv::Mat& gray8, cv::Mat* qx, cv::Mat* qy) {
  static const cv::Mat k121 = (cv::Mat_<float>(3, 1) << 1, 2, 1);
  static cv::Mat x, x2, gx, gy, s, q, s2, d, den;
  gray8.convertTo(x, CV_32F);
  cv::Sobel(x, gx, CV_32F, 1, 0, 3);
  cv::Sobel(x, gy, CV_32F, 0, 1, 3);
  cv::sepFilter2D(x, s, CV_32F, k121, k121);
  cv::multiply(x, x, x2);
  cv::sepFilter2D(x2, q, CV_32F, k121, k121);
  cv::multiply(s, s, s2);
  cv::addWeighted(q, 16.0, s2, -1.0, 256.0, d);
  cv::sqrt(d, den);
  cv::divide(gx, den, gx, 127.0 * std::sqrt(2.0));
  cv::divide(gy, den, gy, 127.0 * std::sqrt(2.0));
  gx.convertTo(*qx, CV_8S);
  gy.convertTo(*qy, CV_8S);
}

void BM_CnsImageOpenCV(benchmark::State& state) {
  cv::setNumThreads(1);
  const perc::GrayImage& g = Frame();
  const cv::Mat gray(g.height, g.width, CV_8UC1, const_cast<uint8_t*>(g.pixels.data()));
  cv::Mat qx, qy;
  // Sanity: the baseline computes the same image (interior, within one int8 level).
  CnsOpenCV(gray, &qx, &qy);
  const perc::CnsImage ours = perc::ComputeCnsImage(g).value();
  int worst = 0;
  for (int v = 1; v + 1 < g.height; ++v) {
    for (int u = 1; u + 1 < g.width; ++u) {
      worst = std::max({worst, std::abs(qx.at<int8_t>(v, u) - ours.x(u, v)),
                        std::abs(qy.at<int8_t>(v, u) - ours.y(u, v))});
    }
  }
  if (worst > 1) state.SkipWithError("OpenCV baseline disagrees with ComputeCnsImage");
  for (auto _ : state) {
    CnsOpenCV(gray, &qx, &qy);
    benchmark::DoNotOptimize(qx.data);
    benchmark::DoNotOptimize(qy.data);
  }
  state.SetItemsProcessed(state.iterations() * g.width * g.height);
}
BENCHMARK(BM_CnsImageOpenCV)->Unit(benchmark::kMicrosecond);

// A circle of radius 40 px around the image centre, 100 points, radial normals.
const perc::Contour& Circle() {
  static const perc::Contour c = [] {
    std::vector<perc::ContourPoint> pts;
    for (int i = 0; i < 100; ++i) {
      const double t = 2 * M_PI * i / 100;
      pts.push_back({static_cast<int>(std::lround(40 * std::cos(t))),
                     static_cast<int>(std::lround(40 * std::sin(t))), t});
    }
    return perc::MakeContour(pts).value();
  }();
  return c;
}

const perc::CnsImage& FrameCns() {
  static const perc::CnsImage c = perc::ComputeCnsImage(Frame()).value();
  return c;
}

void BM_ContourResponse8x8(benchmark::State& state) {
  const perc::CnsImage& cns = FrameCns();
  const perc::Contour& c = Circle();
  int i = 0;
  for (auto _ : state) {
    const int x0 = 300 + 8 * (i & 3), y0 = 220 + 8 * ((i >> 2) & 3);
    benchmark::DoNotOptimize(perc::ContourResponse8x8(cns, c, x0, y0));
    ++i;
  }
  state.SetItemsProcessed(state.iterations() * 64);  // shifted contours
}
BENCHMARK(BM_ContourResponse8x8);

void BM_ContourResponse16x16(benchmark::State& state) {
  const perc::CnsImage& cns = FrameCns();
  const perc::Contour& c = Circle();
  int i = 0;
  for (auto _ : state) {
    const int x0 = 296 + 16 * (i & 1), y0 = 216 + 16 * ((i >> 1) & 1);
    benchmark::DoNotOptimize(perc::ContourResponse16x16(cns, c, x0, y0));
    ++i;
  }
  state.SetItemsProcessed(state.iterations() * 256);
}
BENCHMARK(BM_ContourResponse16x16);

void BM_ContourResponseSingle(benchmark::State& state) {
  const perc::CnsImage& cns = FrameCns();
  const perc::Contour& c = Circle();
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(perc::ContourResponse(cns, c, 300 + (i & 31), 220 + ((i >> 5) & 31)));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ContourResponseSingle);

}  // namespace
