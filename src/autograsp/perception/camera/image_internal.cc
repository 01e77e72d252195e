#include "autograsp/perception/camera/image_internal.h"

#include <sstream>

namespace autograsp::perception::internal {

Status ValidateImage(const robot::CameraImage& image, const std::string& what) {
  std::ostringstream os;
  const std::string cam = image.camera.empty() ? std::string("<unnamed>") : image.camera;
  if (image.width <= 0 || image.height <= 0) {
    os << what << ": image from camera '" << cam << "' has size " << image.width << "x"
       << image.height << "; expected positive width and height";
    return InvalidInput(os.str());
  }
  const size_t expected = static_cast<size_t>(image.width) * image.height * 3;
  if (image.rgb.size() != expected) {
    os << what << ": image from camera '" << cam << "' (" << image.width << "x" << image.height
       << ") has " << image.rgb.size() << " RGB bytes; expected width*height*3 = " << expected;
    return InvalidInput(os.str());
  }
  return Status::Ok();
}

cv::Mat WrapRgb(const robot::CameraImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3,
                 const_cast<uint8_t*>(image.rgb.data()));  // read-only by contract
}

}  // namespace autograsp::perception::internal
