#pragma once
/// Private to sim/: the state behind TrialReplay (a copy of the model and the
/// kept states), and what SimWorld keeps while a replay runs.
#include <mujoco/mujoco.h>

#include <vector>

#include "autograsp/sim/trial_replay.h"

namespace autograsp::sim {

/// The states a replay keeps: per frame the sim time, qpos and the mocap
/// bodies' poses, contiguous frame after frame.
struct ReplayFrames {
  double period_s = 0;  ///< 1 / rate, s; 0 while no replay runs
  double next_s = 0;    ///< sim time of the next frame to keep, s
  std::vector<double> time_s;
  std::vector<mjtNum> qpos, mocap_pos, mocap_quat;
  int size() const { return static_cast<int>(time_s.size()); }
  /// Appends the state of `d` (of model `m`).
  void Keep(const mjModel* m, const mjData* d);
};

struct TrialReplay::Impl {
  mjModel* m = nullptr;  ///< owned copy
  ReplayFrames frames;
  ~Impl();
  /// Sets `d` to frame `frame` and computes the poses of bodies, geoms,
  /// cameras and lights (mj_kinematics, mj_comPos, mj_camlight).
  void SetFrame(mjData* d, int frame) const;
};

}  // namespace autograsp::sim
