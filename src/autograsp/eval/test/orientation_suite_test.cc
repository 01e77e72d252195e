// The orientation suite: the errors it reports before any image is drawn.
#include "autograsp/eval/orientation_suite.h"

#include <gtest/gtest.h>

#include <string>

namespace autograsp::eval {
namespace {

TEST(OrientationEval, MissingWeightsIsAClearError) {
  OrientationEvalOptions o;
  o.samples = 2;
  o.cnns = {{"cnn", "/nonexistent/w.pt"}};
  Result<SuiteReport> r = RunOrientationEval(o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("/nonexistent/w.pt"), std::string::npos);
}

}  // namespace
}  // namespace autograsp::eval
