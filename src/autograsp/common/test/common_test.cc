#include <gtest/gtest.h>

#include "autograsp/common/check.h"
#include "autograsp/common/rng.h"
#include "autograsp/common/status.h"

namespace autograsp {
namespace {

TEST(StatusTest, OkAndFailure) {
  EXPECT_TRUE(Status::Ok().ok());
  Status s = NoSolution("ik: target 2.1 m away, reach 1.4 m");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.ToString(), "no_solution: ik: target 2.1 m away, reach 1.4 m");
}

TEST(StatusTest, ResultValueOnFailureThrows) {
  Result<int> r = NotFound("no red blob");
  EXPECT_FALSE(r.ok());
  EXPECT_THROW(r.value(), std::logic_error);
  Result<int> v = 3;
  EXPECT_EQ(*v, 3);
}

TEST(CheckTest, FailingCheckNamesCondition) {
  try {
    AG_CHECK(1 + 1 == 3, "arithmetic " << 2);
    FAIL() << "no throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("1 + 1 == 3"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("arithmetic 2"), std::string::npos);
  }
}

TEST(RngTest, SameSeedSameSequenceAndSaneMoments) {
  Rng a(42), b(42);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = a.Normal();
    EXPECT_EQ(x, b.Normal());
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
  for (int i = 0; i < 1000; ++i) {
    const int k = a.UniformInt(2, 5);
    EXPECT_GE(k, 2);
    EXPECT_LE(k, 5);
  }
}

}  // namespace
}  // namespace autograsp
