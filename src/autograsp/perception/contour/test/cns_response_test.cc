#include "autograsp/perception/contour/cns_response.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "autograsp/perception/contour/test/gray_images.h"

namespace autograsp::perception {
namespace {

GrayImage Make(int w, int h, const std::function<int(int, int)>& f) {
  return testing::MakeGray(w, h, f);
}

// A vertical contour at column u, rows [v0, v1), all normals at angle t.
Contour Line(int u, int v0, int v1, double t) {
  std::vector<ContourPoint> pts;
  for (int v = v0; v < v1; ++v) pts.push_back({u, v, t});
  return MakeContour(pts).value();
}

// Blurred vertical edge at column 40: a linear ramp of 40 levels per pixel.
CnsImage RampEdge() {
  return ComputeCnsImage(Make(80, 60, [](int u, int) { return 128 + 40 * (u - 40); })).value();
}

TEST(CnsResponseTest, EdgeContourOnRampEdgeIsNearOne) {
  const CnsImage cns = RampEdge();
  const Contour c = Line(40, 10, 50, 0.0);
  EXPECT_NEAR(ContourResponse(cns, c, 0, 0), 1.0, 0.02);
  // The sign of the normal does not matter (squared product).
  EXPECT_NEAR(ContourResponse(cns, Line(40, 10, 50, M_PI), 0, 0), 1.0, 0.02);
  // Perpendicular normal: ~0; displaced into the flat region: 0.
  EXPECT_LT(ContourResponse(cns, Line(40, 10, 50, M_PI / 2), 0, 0), 0.01);
  EXPECT_EQ(ContourResponse(cns, c, 5, 0), 0.0);
  EXPECT_EQ(ContourResponse(cns, c, -6, 3), 0.0);
  // A 30 degree mismatch gives cos^2(30 deg) (eq. 5).
  EXPECT_NEAR(ContourResponse(cns, Line(40, 10, 50, M_PI / 6), 0, 0), 0.75, 0.02);
}

TEST(CnsResponseTest, SharpStepGivesTwoThirds) {
  const CnsImage cns =
      ComputeCnsImage(Make(80, 60, [](int u, int) { return u < 40 ? 60 : 180; })).value();
  EXPECT_NEAR(ContourResponse(cns, Line(39, 5, 55, 0.0), 0, 0), 2.0 / 3, 0.02);
  EXPECT_NEAR(ContourResponse(cns, Line(40, 5, 55, 0.0), 0, 0), 2.0 / 3, 0.02);
  EXPECT_LT(ContourResponse(cns, Line(40, 5, 55, M_PI / 2), 0, 0), 0.01);
}

TEST(CnsResponseTest, DiagonalEdge) {
  // Ramp along (1, 1) / sqrt(2): normal at 45 degrees.
  const CnsImage cns =
      ComputeCnsImage(Make(80, 80, [](int u, int v) { return 128 + 20 * (u + v - 80); })).value();
  std::vector<ContourPoint> pts;
  for (int i = 30; i < 50; ++i) pts.push_back({i, 80 - i, M_PI / 4});
  const Contour c = MakeContour(pts).value();
  EXPECT_NEAR(ContourResponse(cns, c, 0, 0), 1.0, 0.03);
  for (auto& p : pts) p.normal_rad = -M_PI / 4;
  EXPECT_LT(ContourResponse(cns, MakeContour(pts).value(), 0, 0), 0.01);
}

TEST(CnsResponseTest, BlockPeaksAtTheEdge) {
  // Sharp step between columns 39 and 40; the contour starts 3 px left of it.
  const CnsImage cns =
      ComputeCnsImage(Make(80, 60, [](int u, int) { return u < 40 ? 60 : 180; })).value();
  const Contour c = Line(36, 10, 40, 0.0);
  const std::array<double, 64> r = ContourResponse8x8(cns, c, 0, 2);
  for (int dy = 0; dy < 8; ++dy) {
    for (int dx = 0; dx < 8; ++dx) {
      if (dx == 3 || dx == 4) {
        EXPECT_NEAR(r[dy * 8 + dx], 2.0 / 3, 0.02);
      } else {
        EXPECT_EQ(r[dy * 8 + dx], 0.0) << dx;
      }
    }
  }
}

Contour RandomContour(int n, int w, int h, int margin, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> du(-margin, w + margin), dv(-margin, h + margin);
  std::uniform_real_distribution<double> dt(-M_PI, M_PI);
  std::vector<ContourPoint> pts;
  for (int i = 0; i < n; ++i) pts.push_back({du(rng), dv(rng), dt(rng)});
  return MakeContour(pts).value();
}

CnsImage RandomCns(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 255);
  return ComputeCnsImage(Make(w, h, [&](int, int) { return d(rng); })).value();
}

TEST(CnsResponseTest, BlocksEqualSingleEvaluationsExactly) {
  const CnsImage cns = RandomCns(200, 150, 9);
  // Interior points, and points spread beyond the border and the padding.
  for (int margin : {-20, 30}) {
    const Contour c = RandomContour(120, 200, 150, margin, 11 + margin);
    for (auto [x0, y0] : {std::pair{0, 0}, std::pair{-13, 5}, std::pair{37, -24},
                          std::pair{190, 140}, std::pair{-230, 0}}) {
      for (bool simd : {false, true}) {
        const std::array<double, 64> b8 = ContourResponse8x8(cns, c, x0, y0, simd);
        const std::array<double, 256> b16 = ContourResponse16x16(cns, c, x0, y0, simd);
        for (int dy = 0; dy < 16; ++dy) {
          for (int dx = 0; dx < 16; ++dx) {
            const double single = ContourResponse(cns, c, x0 + dx, y0 + dy);
            ASSERT_EQ(b16[dy * 16 + dx], single) << x0 << "," << y0 << " + " << dx << "," << dy;
            if (dx < 8 && dy < 8) {
              ASSERT_EQ(b8[dy * 8 + dx], single);
            }
          }
        }
      }
    }
  }
  // Something non-trivial was compared.
  const Contour c = RandomContour(120, 200, 150, -20, 11 - 20);
  EXPECT_GT(ContourResponse(cns, c, 0, 0), 0.05);
}

TEST(CnsResponseTest, PointResponsesAreTheTermsOfTheMean) {
  const CnsImage cns = RandomCns(200, 150, 5);
  const Contour c = RandomContour(150, 200, 150, -20, 3);  // some points outside
  for (auto [x0, y0] : {std::pair{0, 0}, std::pair{-13, 5}, std::pair{300, 0}}) {
    const std::vector<double> r = ContourPointResponses(cns, c, x0, y0);
    ASSERT_EQ(r.size(), c.size());
    double sum = 0;
    for (size_t i = 0; i < r.size(); ++i) {
      // Each term is the one-point contour's response.
      Contour one;
      one.u = {c.u[i]};
      one.v = {c.v[i]};
      one.normal = {c.normal[2 * i], c.normal[2 * i + 1]};
      ASSERT_EQ(r[i], ContourResponse(cns, one, x0, y0)) << i;
      sum += r[i];
    }
    EXPECT_NEAR(sum / r.size(), ContourResponse(cns, c, x0, y0), 1e-12);
  }
  EXPECT_TRUE(ContourPointResponses(cns, Contour{}, 0, 0).empty());
}

TEST(CnsResponseTest, OutOfImagePointsContributeZero) {
  const CnsImage cns = RampEdge();
  // Half of the points lie on the zero bottom border row or beyond it: the mean halves.
  const double inside = ContourResponse(cns, Line(40, 20, 50, 0.0), 0, 0);
  const double half = ContourResponse(cns, Line(40, 29, 89, 0.0), 0, 0);
  EXPECT_GT(inside, 0.9);
  EXPECT_NEAR(half, inside / 2, 1e-12);
  EXPECT_NEAR(ContourResponse8x8(cns, Line(40, 29, 89, 0.0), 0, 0)[0], inside / 2, 1e-12);
  EXPECT_EQ(ContourResponse(cns, Line(40, 20, 50, 0.0), 1000, 0), 0.0);
  EXPECT_EQ(ContourResponse(cns, Line(40, 20, 50, 0.0), 0, -1000000), 0.0);
  const std::array<double, 64> far = ContourResponse8x8(cns, Line(40, 20, 50, 0.0), -500, 0);
  EXPECT_TRUE(std::all_of(far.begin(), far.end(), [](double r) { return r == 0; }));
  EXPECT_EQ(ContourResponse(cns, Contour{}, 0, 0), 0.0);
}

TEST(CnsResponseTest, MakeContourRejectsBadInput) {
  EXPECT_EQ(MakeContour({}).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(MakeContour({{1, 2, std::nan("")}}).status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(MakeContour({{1 << 21, 2, 0.0}}).status().code(), StatusCode::kInvalidInput);
  std::vector<ContourPoint> many(Contour::kMaxPoints + 1);
  EXPECT_EQ(MakeContour(many).status().code(), StatusCode::kInvalidInput);
  const Contour c = MakeContour({{3, 4, M_PI / 3}}).value();
  EXPECT_EQ(c.normal[0], 45);
  EXPECT_EQ(c.normal[1], 78);
}

}  // namespace
}  // namespace autograsp::perception
