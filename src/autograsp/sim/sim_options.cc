#include "autograsp/sim/sim_options.h"

#include <cmath>

namespace autograsp::sim {

Status SimOptions::Check() const {
  if (scene_path.empty()) return InvalidInput("SimOptions.scene_path: empty");
  if (!std::isfinite(control_period_s) || control_period_s <= 0) {
    return InvalidInput("SimOptions.control_period_s: expected > 0, got " +
                        std::to_string(control_period_s));
  }
  if (!std::isfinite(noise.pixel_sigma) || noise.pixel_sigma < 0) {
    return InvalidInput("SimOptions.noise.pixel_sigma: expected >= 0, got " +
                        std::to_string(noise.pixel_sigma));
  }
  if (!std::isfinite(noise.depth_sigma_m) || noise.depth_sigma_m < 0) {
    return InvalidInput("SimOptions.noise.depth_sigma_m: expected >= 0, got " +
                        std::to_string(noise.depth_sigma_m));
  }
  if (!(light_intensity_jitter >= 0 && light_intensity_jitter < 1)) {
    return InvalidInput("SimOptions.light_intensity_jitter: expected in [0, 1), got " +
                        std::to_string(light_intensity_jitter));
  }
  if (!(frame_drop_probability >= 0 && frame_drop_probability <= 1)) {
    return InvalidInput("SimOptions.frame_drop_probability: expected in [0, 1], got " +
                        std::to_string(frame_drop_probability));
  }
  AG_RETURN_IF_ERROR(streams.encoders.Check("SimOptions.streams.encoders"));
  AG_RETURN_IF_ERROR(streams.hands.Check("SimOptions.streams.hands"));
  AG_RETURN_IF_ERROR(streams.force_torque.Check("SimOptions.streams.force_torque"));
  AG_RETURN_IF_ERROR(streams.tactile.Check("SimOptions.streams.tactile"));
  AG_RETURN_IF_ERROR(limits.Check());
  AG_RETURN_IF_ERROR(faults.Check());
  return instance_errors.Check();
}

Status FaultOptions::Check() const {
  for (auto [field, value, hi] : {std::tuple{"extra_mount_error_m", extra_mount_error_m, 0.1},
                                  std::tuple{"encoder_noise_rad", encoder_noise_rad, 0.1},
                                  std::tuple{"joint_friction_Nm", joint_friction_Nm, 100.0},
                                  std::tuple{"push_impulse_Ns", push_impulse_Ns, 10.0},
                                  std::tuple{"image_latency_s", image_latency_s, 0.5}}) {
    if (!(value >= 0 && value <= hi)) {
      return InvalidInput(std::string("SimOptions.faults.") + field + ": expected in [0, " +
                          std::to_string(hi) + "], got " + std::to_string(value));
    }
  }
  if (dead_hand_actuator < -1 || dead_hand_actuator > 31) {
    return InvalidInput("SimOptions.faults.dead_hand_actuator: expected -1 (none) or an actuator "
                        "index in [0, 31], got " + std::to_string(dead_hand_actuator));
  }
  return Status::Ok();
}

Status LimitMonitorOptions::Check() const {
  const auto bad = [](const char* field, const char* expected, double v) {
    return InvalidInput(std::string("SimOptions.limits.") + field + ": expected " + expected +
                        ", got " + std::to_string(v));
  };
  if (!(position_tolerance_rad >= 0) || !std::isfinite(position_tolerance_rad)) {
    return bad("position_tolerance_rad", ">= 0", position_tolerance_rad);
  }
  if (!(velocity_tolerance >= 0) || !std::isfinite(velocity_tolerance)) {
    return bad("velocity_tolerance", ">= 0", velocity_tolerance);
  }
  if (!(max_contact_force_N > 0)) return bad("max_contact_force_N", "> 0", max_contact_force_N);
  if (!(table_zone_m >= 0) || !std::isfinite(table_zone_m)) {
    return bad("table_zone_m", ">= 0", table_zone_m);
  }
  if (!(table_zone_speed_m_s > 0)) {
    return bad("table_zone_speed_m_s", "> 0", table_zone_speed_m_s);
  }
  return Status::Ok();
}

Status SensorStreamOptions::Check(const std::string& field) const {
  if (!(lag_s >= 0 && lag_s <= 1)) {
    return InvalidInput(field + ".lag_s: expected in [0, 1] s, got " + std::to_string(lag_s));
  }
  if (!(drop_probability >= 0 && drop_probability < 1)) {
    return InvalidInput(field + ".drop_probability: expected in [0, 1), got " +
                        std::to_string(drop_probability));
  }
  return Status::Ok();
}

Status InstanceErrorOptions::Check() const {
  const auto bad = [](const std::string& field, const std::string& problem) {
    return InvalidInput("SimOptions.instance_errors." + field + ": " + problem);
  };
  const auto sigma_ok = [](double s) { return std::isfinite(s) && s >= 0; };
  if (!sigma_ok(camera_position_sigma_m) || camera_position_sigma_m > 0.1) {
    return bad("camera_position_sigma_m", "expected in [0, 0.1] m");
  }
  if (!sigma_ok(camera_rotation_sigma_rad) || camera_rotation_sigma_rad > 0.2) {
    return bad("camera_rotation_sigma_rad", "expected in [0, 0.2] rad");
  }
  if (!sigma_ok(encoder_offset_sigma_rad) || encoder_offset_sigma_rad > 0.1) {
    return bad("encoder_offset_sigma_rad", "expected in [0, 0.1] rad");
  }
  if (!(mass_scale_min > 0 && mass_scale_min <= mass_scale_max && std::isfinite(mass_scale_max))) {
    return bad("mass_scale_min/max", "expected 0 < min <= max");
  }
  if (!(friction_scale_min > 0 && friction_scale_min <= friction_scale_max &&
        std::isfinite(friction_scale_max))) {
    return bad("friction_scale_min/max", "expected 0 < min <= max");
  }
  return Status::Ok();
}

Pose DrawMountError(double sp, double sr, Rng* rng_ptr) {
  Rng& rng = *rng_ptr;
  const Vec3 dp(rng.Normal(sp), rng.Normal(sp), rng.Normal(sp));
  const Vec3 dr(rng.Normal(sr), rng.Normal(sr), rng.Normal(sr));
  const Mat3 R = dr.norm() > 0 ? Mat3(Eigen::AngleAxisd(dr.norm(), dr.normalized()))
                               : Mat3::Identity();
  return MakePose(R, dp);
}

}  // namespace autograsp::sim
