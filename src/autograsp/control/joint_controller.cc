#include "autograsp/control/joint_controller.h"

#include <cmath>
#include <sstream>

#include "autograsp/common/check.h"
#include "autograsp/control/joint_gains.h"

namespace autograsp::control {

namespace {

bool NonNegativeFinite(const Eigen::VectorXd& v) { return v.allFinite() && (v.array() >= 0).all(); }

void CheckSize(const Eigen::VectorXd& v, int n, const char* what, bool may_be_empty) {
  if (v.size() == n || (may_be_empty && v.size() == 0)) return;
  std::ostringstream os;
  os << "JointTrackingController::Compute: expected " << what << " of size " << n
     << (may_be_empty ? " (or empty)" : "") << ", got " << v.size();
  throw UsageError(os.str());
}

}  // namespace

Status JointControllerOptions::Check() const {
  auto bad = [](const std::string& m) { return InvalidInput("JointControllerOptions: " + m); };
  if (kp.size() == 0 || kd.size() != kp.size())
    return bad("kp and kd must be non-empty and of equal size");
  if (!NonNegativeFinite(kp)) return bad("kp must be finite and >= 0 (N m/rad)");
  if (!NonNegativeFinite(kd)) return bad("kd must be finite and >= 0 (N m s/rad)");
  if (!(payload_kg >= 0) || !std::isfinite(payload_kg))
    return bad("payload_kg must be finite and >= 0");
  if (!g_root.allFinite()) return bad("g_root must be finite");
  return Status::Ok();
}

Result<JointControllerOptions> JointControllerOptions::ForArm(const robot::ArmKinematics& arm,
                                                              double control_period_s) {
  JointGainDesign design;
  design.control_period_s = control_period_s;
  Result<JointGains> gains = DesignJointGains(arm, design);
  if (!gains.ok()) return gains.status();
  JointControllerOptions o;
  o.kp = gains->kp;
  o.kd = gains->kd;
  return o;
}

Result<JointTrackingController> JointTrackingController::Create(
    const robot::ArmKinematics& arm, const JointControllerOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  if (options.kp.size() != arm.num_joints()) {
    std::ostringstream os;
    os << "JointControllerOptions: kp/kd have " << options.kp.size() << " entries, the arm ("
       << arm.root_name() << " -> " << arm.tip_name() << ") has " << arm.num_joints() << " joints";
    return InvalidInput(os.str());
  }
  return JointTrackingController(arm, options);
}

void JointTrackingController::set_payload_kg(double payload_kg) {
  if (!(payload_kg >= 0) || !std::isfinite(payload_kg)) {
    std::ostringstream os;
    os << "JointTrackingController::set_payload_kg: expected a finite mass >= 0 kg, got "
       << payload_kg;
    throw UsageError(os.str());
  }
  options_.payload_kg = payload_kg;
}

Result<JointCommand> JointTrackingController::Compute(const robot::ArmState& state,
                                                      const JointTarget& desired) const {
  const int n = arm_.num_joints();
  CheckSize(state.q, n, "state.q", false);
  CheckSize(state.qd, n, "state.qd", false);
  CheckSize(desired.q, n, "desired.q", false);
  CheckSize(desired.qd, n, "desired.qd", true);
  CheckSize(desired.qdd, n, "desired.qdd", true);
  if (!state.q.allFinite() || !state.qd.allFinite()) {
    return SensorFailure("JointTrackingController: non-finite joint encoder reading");
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd& qd_d = desired.qd.size() ? desired.qd : zero;
  const Eigen::VectorXd& qdd_d = desired.qdd.size() ? desired.qdd : zero;
  if (!desired.q.allFinite() || !qd_d.allFinite() || !qdd_d.allFinite()) {
    return InvalidInput("JointTrackingController: non-finite desired q, qd or qdd");
  }

  JointCommand cmd;
  const Vec3 g = options_.gravity_feedforward ? options_.g_root : Vec3::Zero();
  if (options_.inverse_dynamics_feedforward) {
    cmd.tau_feedforward_Nm = arm_.InverseDynamics(state.q, qd_d, qdd_d, g, options_.payload_kg) +
                             arm_.damping().cwiseProduct(qd_d);
  } else if (options_.gravity_feedforward) {
    cmd.tau_feedforward_Nm = arm_.GravityTorques(state.q, g, options_.payload_kg);
  } else {
    cmd.tau_feedforward_Nm = zero;
  }
  cmd.tau_unclipped_Nm = options_.kp.cwiseProduct(desired.q - state.q) +
                         options_.kd.cwiseProduct(qd_d - state.qd) + cmd.tau_feedforward_Nm;
  const Eigen::VectorXd& limit = arm_.effort_limits();
  cmd.tau_Nm = cmd.tau_unclipped_Nm.cwiseMax(-limit).cwiseMin(limit);
  for (int i = 0; i < n; ++i) cmd.num_saturated += cmd.tau_Nm[i] != cmd.tau_unclipped_Nm[i];
  return cmd;
}

}  // namespace autograsp::control
