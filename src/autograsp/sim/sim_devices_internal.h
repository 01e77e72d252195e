#pragma once
/// Private to sim/: the simulated drivers behind robot::Robot (one per device
/// of the robot package) and the delivery model of streamed samples (lag and
/// lost samples). Only sim_world*.cc and sim_devices.cc include this.
#include <deque>
#include <string>
#include <vector>

#include "autograsp/common/rng.h"
#include "autograsp/robot/robot_interface.h"
#include "autograsp/sim/sim_options.h"
#include "autograsp/sim/sim_world.h"

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace autograsp::sim::internal {

/// u clipped to actuator a's ctrlrange (if limited).
double ClipToCtrlRange(const mjModel* m, int a, double u);
/// Throws UsageError (naming `who`) unless mode == expected and values has
/// expected_size finite entries.
void CheckCommand(const std::string& who, robot::ControlMode expected, robot::ControlMode mode,
                  size_t expected_size, const Eigen::VectorXd& values);
/// Whether any geom of `body` touches a body outside the robot now.
bool TouchesOutsideRobot(const SimWorld::Impl& w, int body);

/// Delivery of one sensor's samples: each sample measured at stamp_s arrives
/// at stamp_s + lag_s unless it is lost (drop_probability); Latest() is the
/// newest sample that has arrived. The first sample always arrives at once, so
/// that there is always a latest one.
template <class Sample>
class SampleStream {
 public:
  explicit SampleStream(const SensorStreamOptions& options) : options_(options) {}

  /// A sample measured now (its stamp_s is now): queued or lost; then delivers
  /// everything due by now.
  void Push(Sample sample, double now_s, Rng& rng) {
    if (!has_latest_) {
      latest_ = std::move(sample);
      has_latest_ = true;
      return;
    }
    if (options_.drop_probability > 0 && rng.Uniform() < options_.drop_probability) {
      Deliver(now_s);
      return;
    }
    pending_.push_back(std::move(sample));
    Deliver(now_s);
  }
  const Sample& Latest() const { return latest_; }

 private:
  void Deliver(double now_s) {
    while (!pending_.empty() && pending_.front().stamp_s + options_.lag_s <= now_s + 1e-9) {
      latest_ = std::move(pending_.front());
      pending_.pop_front();
    }
  }

  SensorStreamOptions options_;
  bool has_latest_ = false;
  Sample latest_{};
  std::deque<Sample> pending_;
};

/// Base of the streamed drivers: the world, the sample stream, Read().
template <class Interface, class SampleType>
class StreamedDriver : public Interface {
 public:
  SampleType Read() const override { return stream_.Latest(); }

 protected:
  StreamedDriver(SimWorld::Impl& world, const SensorStreamOptions& stream)
      : w_(world), stream_(stream) {}
  SimWorld::Impl& w_;
  SampleStream<SampleType> stream_;
};

/// One chain: torque commands (the manipulator) or position servos (every
/// other chain), encoders with the instance's offsets.
class SimArm final : public StreamedDriver<robot::ArmDriver, robot::ArmState> {
 public:
  SimArm(SimWorld::Impl& world, size_t chain, const SensorStreamOptions& stream);
  const std::string& name() const override;
  int num_joints() const override;
  robot::ControlMode control_mode() const override;
  void Command(robot::ControlMode mode, const Eigen::VectorXd& values) override;
  /// Measures the encoders now and queues the sample.
  void Sample(Rng& rng);

 private:
  size_t chain_;
};

/// The manipulator's parallel-jaw hand: two finger motors (force).
class SimParallelJaw final : public StreamedDriver<robot::HandDriver, robot::HandState> {
 public:
  SimParallelJaw(SimWorld::Impl& world, const SensorStreamOptions& stream);
  const std::string& name() const override;
  robot::HandKind kind() const override { return robot::HandKind::kParallelJaw; }
  robot::ControlMode control_mode() const override { return robot::ControlMode::kForce; }
  const std::vector<std::string>& actuator_names() const override;
  const std::vector<std::string>& joint_names() const override;
  void CommandActuators(robot::ControlMode mode, const Eigen::VectorXd& values) override;
  void Sample(Rng& rng);
};

/// The manipulator's multi-finger hand: one motor per finger, a motor shared
/// by fingers (an underactuated hand's tendon) listed once at its first
/// finger, then the spread motor; in the hand's control mode, positive closes.
class SimMultiFingerHand final : public StreamedDriver<robot::HandDriver, robot::HandState> {
 public:
  SimMultiFingerHand(SimWorld::Impl& world, const SensorStreamOptions& stream);
  const std::string& name() const override;
  robot::HandKind kind() const override { return robot::HandKind::kMultiFinger; }
  robot::ControlMode control_mode() const override;
  const std::vector<std::string>& actuator_names() const override;
  const std::vector<std::string>& joint_names() const override;
  void CommandActuators(robot::ControlMode mode, const Eigen::VectorXd& values) override;
  void Sample(Rng& rng);
};

/// A wrist F/T sensor: the wrench its body receives from its parent.
class SimForceTorque final : public StreamedDriver<robot::ForceTorqueDriver, robot::Wrench> {
 public:
  SimForceTorque(SimWorld::Impl& world, size_t index, const SensorStreamOptions& stream);
  const std::string& name() const override;
  void Sample(Rng& rng);

 private:
  size_t index_;
};

/// A tactile pad: contact normal forces on its link, binned into cells.
class SimTactile final : public StreamedDriver<robot::TactileDriver, robot::TactileFrame> {
 public:
  SimTactile(SimWorld::Impl& world, size_t index, const SensorStreamOptions& stream);
  const std::string& name() const override;
  int rows() const override;
  int cols() const override;
  void Sample(Rng& rng);

 private:
  size_t index_;
};

/// A camera (the robot's or the cell's): renders on Capture().
class SimCamera final : public robot::CameraDriver {
 public:
  SimCamera(SimWorld::Impl& world, size_t index);
  const std::string& name() const override;
  int width() const override;
  int height() const override;
  bool has_depth() const override { return true; }
  Result<robot::CameraImage> Capture(bool with_depth) override;

 private:
  SimWorld::Impl& w_;
  size_t index_;
};

}  // namespace autograsp::sim::internal
