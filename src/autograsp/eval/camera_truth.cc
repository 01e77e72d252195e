#include "autograsp/eval/camera_truth.h"

namespace autograsp::eval {

perception::CameraIntrinsics IntrinsicsFromTruth(const sim::CameraTruth& t) {
  perception::CameraIntrinsics K;
  K.K << t.fx, 0, t.cx, 0, t.fy, t.cy, 0, 0, 1;
  K.width = t.width;
  K.height = t.height;
  return K;
}

perception::StereoRig RigFromTruth(const sim::CameraTruth& left, const sim::CameraTruth& right) {
  perception::StereoRig rig;
  rig.left = IntrinsicsFromTruth(left);
  rig.right = IntrinsicsFromTruth(right);
  rig.X_LR = left.X_WC.inverse() * right.X_WC;
  return rig;
}

}  // namespace autograsp::eval
