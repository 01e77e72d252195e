#include "autograsp/perception/contour/cns_image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "autograsp/perception/camera/test/synthetic_images.h"
#include "autograsp/perception/contour/test/gray_images.h"

namespace autograsp::perception {
namespace {

GrayImage Make(int w, int h, const std::function<int(int, int)>& f) {
  return testing::MakeGray(w, h, f);
}

GrayImage RandomImage(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 255);
  return Make(w, h, [&](int, int) { return d(rng); });
}

// Smooth shading, anti-aliased rectangles of several contrasts, sensor noise.
GrayImage RealLookingImage() {
  robot::CameraImage im = testing::Gray(640, 480, 90);
  for (int v = 0; v < im.height; ++v) {
    for (int u = 0; u < im.width; ++u) {
      for (int c = 0; c < 3; ++c)
        im.rgb[3 * (v * im.width + u) + c] = static_cast<uint8_t>(60 + u / 8 + v / 12);
    }
  }
  testing::FillRotatedRect(&im, {200, 180}, 120, 60, 0.3, cv::Scalar(200, 190, 180));
  testing::FillRotatedRect(&im, {420, 300}, 90, 140, -0.7, cv::Scalar(40, 30, 35));
  testing::FillRotatedRect(&im, {500, 120}, 50, 50, 1.1, cv::Scalar(110, 100, 95));
  testing::AddNoise(&im, 2.5, 5);
  return GrayFromRgb(im).value();
}

float At(const std::vector<float>& p, int w, int u, int v) {
  return p[static_cast<size_t>(v) * w + u];
}

double MaxDiff(const CnsFloatImage& a, const CnsFloatImage& b) {
  double m = 0;
  for (size_t i = 0; i < a.cx.size(); ++i) {
    m = std::max({m, std::abs(double{a.cx[i]} - b.cx[i]), std::abs(double{a.cy[i]} - b.cy[i])});
  }
  return m;
}

CnsOptions Opts(bool simd, double reg = 256) {
  CnsOptions o;
  o.use_simd = simd;
  o.regularizer = reg;
  return o;
}

TEST(CnsImageTest, VerticalStepEdge) {
  // Columns < 20 are 50, >= 20 are 200: the edge lies between columns 19 and 20.
  const GrayImage g = Make(40, 30, [](int u, int) { return u < 20 ? 50 : 200; });
  // gx = 4 * 150, weighted variance 3/16 * 150^2: cns_x = sqrt(2) 600 / sqrt(48 150^2 + 256).
  const double expected = std::sqrt(2.0) * 600 / std::sqrt(48.0 * 150 * 150 + 256);
  EXPECT_NEAR(expected, std::sqrt(2.0 / 3), 2e-4);
  for (bool simd : {false, true}) {
    const CnsFloatImage ref = ComputeCnsImageReference(g).value();
    const CnsFloatImage fast = ComputeCnsImageFloat(g, Opts(simd)).value();
    const CnsImage q = ComputeCnsImage(g, Opts(simd)).value();
    for (const CnsFloatImage* c : {&ref, &fast}) {
      for (int v = 1; v < 29; ++v) {
        for (int u : {19, 20}) {
          EXPECT_NEAR(At(c->cx, 40, u, v), expected, 1e-4) << u << "," << v;
          EXPECT_NEAR(At(c->cy, 40, u, v), 0, 1e-6);
        }
        for (int u : {1, 5, 17, 22, 30, 38}) {
          EXPECT_EQ(At(c->cx, 40, u, v), 0.f);
          EXPECT_EQ(At(c->cy, 40, u, v), 0.f);
        }
      }
    }
    EXPECT_EQ(q.x(19, 10), std::lround(127 * expected));
    EXPECT_EQ(q.x(20, 10), std::lround(127 * expected));
    EXPECT_EQ(q.y(20, 10), 0);
    EXPECT_EQ(q.x(10, 10), 0);
    // Border pixels are zero, outside reads zero.
    EXPECT_EQ(q.x(0, 10), 0);
    EXPECT_EQ(q.x(19, 0), 0);
    EXPECT_EQ(q.x(20, 29), 0);
    EXPECT_EQ(q.x(-3, 10), 0);
    // A dark-to-bright edge the other way round points to -u.
    const GrayImage flipped = Make(40, 30, [](int u, int) { return u < 20 ? 200 : 50; });
    EXPECT_EQ(ComputeCnsImage(flipped, Opts(simd)).value().x(20, 10), -std::lround(127 * expected));
  }
}

TEST(CnsImageTest, HorizontalStepEdge) {
  const GrayImage g = Make(37, 23, [](int, int v) { return v < 11 ? 30 : 130; });
  const double expected = std::sqrt(2.0) * 400 / std::sqrt(48.0 * 100 * 100 + 256);
  for (bool simd : {false, true}) {
    const CnsFloatImage fast = ComputeCnsImageFloat(g, Opts(simd)).value();
    for (int u = 1; u < 36; ++u) {
      for (int v : {10, 11}) {
        EXPECT_NEAR(At(fast.cy, 37, u, v), expected, 1e-4) << u << "," << v;
        EXPECT_NEAR(At(fast.cx, 37, u, v), 0, 1e-6);
      }
      EXPECT_EQ(At(fast.cy, 37, u, 5), 0.f);
      EXPECT_EQ(At(fast.cy, 37, u, 15), 0.f);
    }
    const CnsImage q = ComputeCnsImage(g, Opts(simd)).value();
    EXPECT_EQ(q.y(33, 11), std::lround(127 * expected));  // in the scalar tail of the AVX2 path
    EXPECT_EQ(q.y(4, 10), std::lround(127 * expected));
  }
}

TEST(CnsImageTest, LinearRampHasNormOne) {
  // A ramp is the "purest" gradient: |cns| = sqrt(D / (D + r)) -> 1.
  const GrayImage g = Make(40, 20, [](int u, int) { return 20 + 10 * u / 2; });
  const GrayImage steep = Make(40, 20, [](int u, int) { return 10 * u - 50; });
  const CnsFloatImage c = ComputeCnsImageFloat(steep, Opts(true, 1e-6)).value();
  for (int u = 7; u < 29; ++u) {
    EXPECT_NEAR(At(c.cx, 40, u, 10), 1.0, 1e-5) << u;
    EXPECT_NEAR(At(c.cy, 40, u, 10), 0.0, 1e-6);
  }
  // With the default regularizer, D = 256 * 12.5 * 4 = 12800 for slope 10: 0.990.
  const CnsFloatImage r = ComputeCnsImageFloat(steep).value();
  EXPECT_NEAR(At(r.cx, 40, 15, 10), std::sqrt(12800.0 / (12800 + 256)), 1e-5);
  // Slope 5: D = 3200, the regularizer lowers |cns| to 0.962.
  EXPECT_NEAR(At(ComputeCnsImageFloat(g).value().cx, 40, 15, 10), std::sqrt(3200.0 / 3456), 1e-5);
}

TEST(CnsImageTest, OffsetInvarianceIsExact) {
  const GrayImage g = Make(64, 48, [](int u, int v) { return 40 + ((u * 7 + v * 13) % 37) * 3; });
  const GrayImage shifted = Make(64, 48, [&](int u, int v) { return g.pixels[v * 64 + u] + 57; });
  for (bool simd : {false, true}) {
    const CnsImage a = ComputeCnsImage(g, Opts(simd)).value();
    const CnsImage b = ComputeCnsImage(shifted, Opts(simd)).value();
    EXPECT_EQ(a.data, b.data);
  }
}

TEST(CnsImageTest, GainInvarianceExceptWhereRegularizerMatters) {
  // X in [20, 120] (textured, with a low-contrast patch), Y = 2 X + 10.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> texture(20, 120), faint(70, 71);
  const GrayImage g =
      Make(96, 64, [&](int u, int v) { return (u > 60 && v > 30) ? faint(rng) : texture(rng); });
  const GrayImage y = Make(96, 64, [&](int u, int v) { return 2 * g.pixels[v * 96 + u] + 10; });
  // Without a (practical) regularizer: unchanged within float rounding and 1 int8 level.
  for (bool simd : {false, true}) {
    const CnsFloatImage a = ComputeCnsImageFloat(g, Opts(simd, 1e-6)).value();
    const CnsFloatImage b = ComputeCnsImageFloat(y, Opts(simd, 1e-6)).value();
    EXPECT_LT(MaxDiff(a, b), 1e-5);
    const CnsImage qa = ComputeCnsImage(g, Opts(simd, 1e-6)).value();
    const CnsImage qb = ComputeCnsImage(y, Opts(simd, 1e-6)).value();
    for (size_t i = 0; i < qa.data.size(); ++i)
      ASSERT_LE(std::abs(qa.data[i] - qb.data[i]), 1) << i;
  }
  // With r = 256: unchanged where the local variance dominates r, changed in
  // the faint patch (variance ~0.25 level^2 < 1 level^2 = r / 256).
  const CnsFloatImage a = ComputeCnsImageFloat(g).value();
  const CnsFloatImage b = ComputeCnsImageFloat(y).value();
  double textured = 0, faint_diff = 0;
  for (int v = 1; v < 63; ++v) {
    for (int u = 1; u < 95; ++u) {
      const double d = std::hypot(At(a.cx, 96, u, v) - At(b.cx, 96, u, v),
                                  At(a.cy, 96, u, v) - At(b.cy, 96, u, v));
      if (u < 58 || v < 28) textured = std::max(textured, d);
      if (u > 62 && v > 32) faint_diff = std::max(faint_diff, d);
    }
  }
  EXPECT_LT(textured, 0.01);
  EXPECT_GT(faint_diff, 0.1);
}

TEST(CnsImageTest, FastPathMatchesReferenceOnRandomImage) {
  for (auto [w, h] : {std::pair{640, 480}, std::pair{37, 23}, std::pair{3, 3}, std::pair{18, 5},
                      std::pair{17, 4}, std::pair{35, 7}, std::pair{19, 3}}) {
    const GrayImage g = RandomImage(w, h, 42);
    const CnsFloatImage ref = ComputeCnsImageReference(g).value();
    for (bool simd : {false, true}) {
      EXPECT_LT(MaxDiff(ComputeCnsImageFloat(g, Opts(simd)).value(), ref), 1e-3) << w << "x" << h;
      // The int8 image is the quantized reference within one level.
      const CnsImage q = ComputeCnsImage(g, Opts(simd)).value();
      const CnsImage qr = QuantizeCns(ref);
      int worst = 0;
      for (size_t i = 0; i < q.data.size(); ++i)
        worst = std::max(worst, std::abs(q.data[i] - qr.data[i]));
      EXPECT_LE(worst, 1);
    }
  }
}

TEST(CnsImageTest, FastPathMatchesReferenceOnRealLookingImage) {
  const GrayImage g = RealLookingImage();
  const CnsFloatImage ref = ComputeCnsImageReference(g).value();
  for (bool simd : {false, true}) {
    const CnsFloatImage fast = ComputeCnsImageFloat(g, Opts(simd)).value();
    EXPECT_LT(MaxDiff(fast, ref), 1e-3);
    double norm_max = 0;
    for (size_t i = 0; i < fast.cx.size(); ++i)
      norm_max = std::max(norm_max, std::hypot(double{fast.cx[i]}, double{fast.cy[i]}));
    EXPECT_LE(norm_max, 1.0 + 1e-5);
    EXPECT_GT(norm_max, 0.8);  // the rectangles' edges are there
  }
  // The RGB entry point converts with BT.601 luma first.
  robot::CameraImage rgb = testing::Gray(8, 6, 100);
  rgb.rgb[3 * 20] = 255;
  const GrayImage gray = GrayFromRgb(rgb).value();
  EXPECT_EQ(gray.pixels[20], (77 * 255 + 150 * 100 + 29 * 100 + 128) >> 8);
  EXPECT_EQ(ComputeCnsImageFromRgb(rgb).value().data, ComputeCnsImage(gray).value().data);
}

TEST(CnsImageTest, IntoReusesBufferAndRezeroesBorders) {
  const GrayImage a = RandomImage(50, 40, 3), b = RandomImage(50, 40, 4),
                  small = RandomImage(20, 9, 5);
  for (bool simd : {false, true}) {
    CnsImage out = ComputeCnsImage(a, Opts(simd)).value();
    std::fill(out.data.begin(), out.data.end(), int8_t{99});  // dirty every byte, padding too
    const int8_t* buffer = out.data.data();
    ASSERT_TRUE(ComputeCnsImageInto(b, Opts(simd), &out).ok());
    EXPECT_EQ(out.data.data(), buffer);
    EXPECT_EQ(out.data, ComputeCnsImage(b, Opts(simd)).value().data);
    ASSERT_TRUE(ComputeCnsImageInto(small, Opts(simd), &out).ok());
    EXPECT_EQ(out.width, 20);
    EXPECT_EQ(out.data, ComputeCnsImage(small, Opts(simd)).value().data);
    GrayImage bad = small;
    bad.width = 2;
    EXPECT_EQ(ComputeCnsImageInto(bad, Opts(simd), &out).code(), StatusCode::kInvalidInput);
    EXPECT_EQ(out.width, 20);
  }
}

TEST(CnsImageTest, BadInputIsInvalidInput) {
  GrayImage g = RandomImage(10, 10, 1);
  g.pixels.pop_back();
  EXPECT_EQ(ComputeCnsImage(g).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ComputeCnsImageFloat(g).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ComputeCnsImageReference(g).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ComputeCnsImage(RandomImage(2, 10, 1)).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ComputeCnsImage(GrayImage{}).status().code(), StatusCode::kInvalidInput);
  for (double reg : {0.0, -1.0, std::nan(""), 1e12}) {
    EXPECT_EQ(ComputeCnsImage(RandomImage(10, 10, 1), Opts(true, reg)).status().code(),
              StatusCode::kInvalidInput);
  }
  robot::CameraImage rgb = testing::Gray(8, 6);
  rgb.rgb.pop_back();
  EXPECT_EQ(GrayFromRgb(rgb).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ComputeCnsImageFromRgb(rgb).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ComputeCnsImage(RandomImage(3, 3, 1)).value().width, 3);
}

}  // namespace
}  // namespace autograsp::perception
