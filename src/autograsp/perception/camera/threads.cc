#include "autograsp/perception/camera/threads.h"

#include <opencv2/core.hpp>

namespace autograsp::perception {

void SetImageThreads(int n) { cv::setNumThreads(n < 1 ? 1 : n); }

}  // namespace autograsp::perception
