// The orientation data set's labels.csv (LoadOrientationTrainingSet), in a
// directory that holds one valid image, a.png (a red box on grey), which
// rows may name.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "autograsp/learning/orientation_cnn_training.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir = [] {
    const std::string d = (std::filesystem::temp_directory_path() /
                           ("autograsp_fuzz_dataset_" + std::to_string(getpid())))
                              .string();
    std::filesystem::create_directories(d);
    cv::Mat img(64, 64, CV_8UC3, cv::Scalar(128, 128, 128));
    cv::rectangle(img, cv::Rect(20, 26, 24, 12), cv::Scalar(0, 0, 230), cv::FILLED);
    cv::imwrite(d + "/a.png", img);
    return d;
  }();
  std::ofstream(dir + "/labels.csv", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  (void)autograsp::learning::LoadOrientationTrainingSet(dir);
  return 0;
}
