#pragma once
/// Redundancy resolution for a 7-DOF arm by sampling, as paper 003 (GCM on a
/// Barrett WAM, "searching over 200 nearby shoulder yaw angles ... and
/// directly evaluating the desired objective function") does: one joint, the
/// redundant parameter, is held at each of N values across its range (or a
/// window around the seed's value); IK solves the other joints for the
/// target (SolveIk with locked_joint), sweeping outward from one solution of
/// the whole chain (the anchor) and continuing from the neighbouring
/// sample's solution, so that it follows the self-motion through the anchor;
/// every solution is scored and the lowest cost wins.
///
/// Cost of a solution q (each term in [0, 1], lower is better):
///   w_seed  * |q - q_seed| / (pi sqrt(n))              distance from the seed (the paper's
///                                                      "planned and actual joint angles")
/// + w_limit * mean_i ((q_i - mid_i) / half_range_i)^2  nearness to the hard stops
/// + w_manip * (1 - m(q) / max_k m(q_k))                nearness to a singularity: m is
///                                                      Yoshikawa's sqrt(det(J J^T)) of the
///                                                      position rows, over the solved samples
/// + w_clear * (1 - min(c(q), c_sat) / c_sat)           nearness to collision, when a
///                                                      clearance function c (m) is given;
///                                                      c(q) < 0 (in collision) is rejected.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/inverse_kinematics.h"

namespace autograsp::robot {

/// Options of SolveIkRedundant.
struct RedundancyOptions {
  /// The redundant joint (chain index), sampled; 2 = the third joint, the
  /// upper arm's rotation of a Panda or a WAM, which swings the elbow.
  int joint = 2;
  int samples = 200;  ///< values of the joint tried, >= 2 (the paper: 200)
  double window_rad =
      0;  ///< > 0: sample seed value +- window (clipped to the limits); 0: whole range
  double seed_weight = 1.0;              ///< w_seed, >= 0
  double limit_weight = 1.0;             ///< w_limit, >= 0
  double manipulability_weight = 1.0;    ///< w_manip, >= 0
  double clearance_weight = 1.0;         ///< w_clear, >= 0
  double clearance_saturation_m = 0.05;  ///< c_sat: clearance beyond this scores as this, m, > 0
  int anchor_restarts = 20;              ///< the anchor's random restarts (SolveIk), >= 0
  /// A sweep direction ends after this many samples in a row without a
  /// solution, >= 1 (beyond the end of the self-motion within the limits).
  int max_consecutive_failures = 5;
  /// The per-sample IK (its locked_joint is set per sample; restarts 0 keeps a
  /// sample to the continuation seed and the caller's seed).
  IkOptions ik = [] {
    IkOptions o;
    o.restarts = 0;
    return o;
  }();
  Status Check() const;
};

/// One scored solution (clear of collision).
struct RedundancyCandidate {
  Eigen::VectorXd q;            ///< rad
  double seed_term = 0;         ///< |q - q_seed| / (pi sqrt(n))
  double limit_term = 0;        ///< mean squared normalized offset from mid-range
  double singularity_term = 0;  ///< 1 - m / max m
  double clearance_term = 0;    ///< 1 - min(c, c_sat) / c_sat (0 without a clearance function)
  double manipulability = 0;    ///< m(q), m^3
  double clearance_m = 0;       ///< c(q) (0 without a clearance function), m
  double cost = 0;              ///< the weighted sum
};

/// The chosen solution and what the search saw.
struct RedundantIkSolution {
  IkSolution solution;  ///< the lowest-cost solution (errors recomputed for its q)
  int solved = 0;       ///< samples IK solved (the anchor not counted)
  int rejected = 0;     ///< solutions rejected as in collision (the anchor's included)
  /// Every solution clear of collision: the anchor first (if clear), then the
  /// samples in order of their joint value; `chosen` indexes the winner.
  std::vector<RedundancyCandidate> candidates;
  int chosen = 0;
  /// The winner's scores (its cost, terms, manipulability and clearance).
  const RedundancyCandidate& best() const { return candidates[chosen]; }
};

/// The cost's joint-limit term of q: mean over limited joints of
/// ((q_i - mid_i) / half_range_i)^2 (0 at mid-range, 1 at the stops).
double JointLimitTerm(const ArmKinematics& arm, const Eigen::VectorXd& q);
/// Yoshikawa's manipulability of the Jacobian's position rows, m^3.
double PositionManipulability(const ArmKinematics& arm, const Eigen::VectorXd& q);

/// Clearance of a configuration, m (negative: in collision).
using ClearanceFn = std::function<double(const Eigen::VectorXd& q)>;

/// Errors: kInvalidInput for bad options (a joint outside the chain, an
/// unlimited redundant joint), a bad target or seed (as SolveIk);
/// kNoSolution when the whole chain's IK (the anchor) finds none, or none
/// found is clear of collision (the message gives the counts).
Result<RedundantIkSolution> SolveIkRedundant(const ArmKinematics& arm, const Pose& X_root_target,
                                             const Eigen::VectorXd& q_seed,
                                             const RedundancyOptions& options = {},
                                             const ClearanceFn& clearance = {});

}  // namespace autograsp::robot
