#include "autograsp/planning/problem_file.h"

#include <gtest/gtest.h>

namespace autograsp::planning {
namespace {

const char* kTwo = R"(# two problems
P table_pick 0 2
S 0 -0.785 0 -2.356 0 1.571 0.785
G 0.1 -0.5 0 -2 0 1.5 0.7
O box 0.5 0 0.2 0 0 1.5707963267948966 0.2 0.4 0.6
O cylinder 0.4 0.3 0.1 0 1.5707963267948966 0 0.2 0.05

P cage 7 1
G 1 1 1 1 1 1 1
S 0 0 0 0 0 0 0
O sphere 0.3 -0.2 0.5 0 0 0 0.1
)";

TEST(ProblemFileTest, ParsesAndRoundTrips) {
  auto p = ParsePlanningProblems(kTwo, "two.txt", 7);
  ASSERT_TRUE(p.ok()) << p.status().ToString();
  ASSERT_EQ(p->size(), 2u);
  const PlanningProblem& a = (*p)[0];
  EXPECT_EQ(a.family, "table_pick");
  EXPECT_EQ(a.line, 2);
  EXPECT_DOUBLE_EQ(a.start[3], -2.356);
  ASSERT_EQ(a.obstacles.size(), 2u);
  // Yaw pi/2: the box's 0.4 m side runs along B x.
  EXPECT_NEAR(collision::SignedDistance(a.obstacles[0], Vec3(0.5 + 0.2 + 0.1, 0, 0.2)), 0.1, 1e-12);
  // Pitch pi/2 turns the cylinder's axis onto B x: 0.1 m half height along x.
  EXPECT_NEAR(collision::SignedDistance(a.obstacles[1], Vec3(0.4 + 0.3, 0.3, 0.1)), 0.2, 1e-12);
  EXPECT_EQ((*p)[1].obstacles[0].shape.kind, collision::ShapeKind::kSphere);
  auto text = FormatPlanningProblems(*p);
  ASSERT_TRUE(text.ok());
  auto again = ParsePlanningProblems(*text, "again", 7);
  ASSERT_TRUE(again.ok()) << again.status().ToString();
  ASSERT_EQ(again->size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ((*again)[i].start, (*p)[i].start);
    EXPECT_EQ((*again)[i].goal, (*p)[i].goal);
    for (size_t k = 0; k < (*p)[i].obstacles.size(); ++k) {
      EXPECT_TRUE((*again)[i].obstacles[k].X_BO.isApprox((*p)[i].obstacles[k].X_BO, 1e-12));
    }
  }
}

void ExpectError(const std::string& text, const std::string& part) {
  auto p = ParsePlanningProblems(text, "bad.txt", 7);
  ASSERT_FALSE(p.ok()) << "parsed: " << text;
  EXPECT_EQ(p.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(p.status().message().find(part), std::string::npos) << p.status().message();
}

TEST(ProblemFileTest, ErrorsNameTheLine) {
  const std::string S = "S 0 0 0 0 0 0 0\n", G = "G 0 0 0 0 0 0 0\n";
  ExpectError("S 0 0 0 0 0 0 0\n", "bad.txt:1: 'S' record before any P line");
  ExpectError("P f 0 0\nS 0 0 0\n", "bad.txt:2: S has 3 joint values, the arm 7");
  ExpectError("P f 0 0\n" + S + S, "bad.txt:3: a second S line");
  ExpectError("P f 0 0\n" + S, "bad.txt:1: problem has no G (goal) line");
  ExpectError("P f 0 2\n" + S + G + "O sphere 0 0 0 0 0 0 0.1\n",
              "P declares 2 obstacles, 1 O lines follow");
  ExpectError("P f 0 1\n" + S + G + "O cone 0 0 0 0 0 0 0.1\n", "bad.txt:4: unknown shape 'cone'");
  ExpectError("P f 0 1\n" + S + G + "O box 0 0 0 0 0 0 0.1 0.1\n", "O box needs 9 numbers, got 8");
  ExpectError("P f 0 1\n" + S + G + "O box 0 0 0 0 0 0 0.1 -0.1 0.1\n",
              "bad.txt:4: obstacle 'f_0_o0': box size");
  ExpectError("P f 0 1\n" + S + G + "O sphere 0 nan 0 0 0 0 0.1\n", "'nan' is not finite");
  ExpectError("P f 0 0\nS 0 0 x 0 0 0 0\n", "'x' is not a number");
  ExpectError("P f zero 0\n", "P index 'zero'");
  ExpectError("P f 0 0\n" + S + G + "Q 1\n", "bad.txt:4: unknown record 'Q'");
}

TEST(ProblemFileTest, MissingFileIsNotFound) {
  auto p = LoadPlanningProblems("/nonexistent/problems.txt", 7);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace autograsp::planning
