#pragma once
/// Local pose search on a stereo pair of CNS images (paper 000 "Grab a Mug",
/// Sec. III-B): refinement and tracking of an object pose towards growing
/// stereo contour response.
///
/// Score of a pose X_LO: the mean of the contour responses (cns_response.h)
/// of the mesh contour rasterized (mesh_contour.h) in the left and in the
/// right image, 0.5 (resp_L + resp_R); a camera in which no contour point
/// falls inside the image contributes 0.
///
/// Search: round-robin over the pose's degrees of freedom, one at a time.
/// Image translation is not a DOF of its own but is refined with every
/// step: for the current pose, the pose changed by +step in the DOF and the
/// pose changed by -step, the 8x8 block of responses of the contour shifted
/// by [-4, 3] x [-4, 3] px is computed (ContourResponse8x8) in both images
/// and the two blocks are averaged at equal shifts (exact for a parallel
/// rig such as Nao's head, approximate for a verged one); the maximum of
/// these 3 x 8 x 8 responses, refined to sub-pixel accuracy by a parabola
/// through its neighbours along u and along v, gives the new pose. The image
/// translation is converted into a change of pose by rotating the object
/// about the left camera centre so that its centre's projection moves by
/// the found shift. The 4 remaining DOFs are translation along the viewing
/// ray of the object centre (left camera) and rotations about the object's
/// x, y and z axes through its centre (the z rotation, e.g. the mug's handle
/// angle, can be skipped for rotationally symmetric objects). Each DOF's
/// step is chosen so that it moves the contour by about target_step_px in
/// the left image (from the object's radius and depth). When the unchanged
/// DOF wins, a parabola through the three candidates' responses at the best
/// shift refines the DOF within +-step/2 (the sub-pixel maximum of the
/// 3 x 8 x 8 responses). A new pose is accepted only if its score, evaluated
/// exactly (re-rasterized, no shift), is larger. A step is halved when it
/// does not improve the score, or when the unchanged DOF wins with a shift
/// below 0.5 px; a step won by +-step doubles, up to max_step_growth times
/// its initial size (not in the paper: lets a DOF travel several steps). The
/// search has converged when every DOF's step has shrunk below
/// min_step_fraction of its initial size; it then restarts with full steps
/// (up to max_restarts times) while the previous restart still gained more
/// than restart_min_gain, and stops after max_rounds rounds in any case.
/// Optionally (initial_window_px > 0) the image translation is first
/// searched in a wide window once, as the paper's global search provides
/// (its 64 x 48 response patches) before refinement.
///
/// Frames: L left camera, R right camera (optical: z forward, x right,
/// y down), O object (the mesh's frame). Metres, radians, pixels (px).
#include <cstdint>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/mesh_contour.h"
#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"

namespace autograsp::perception {

/// Choices for RefinePose.
struct LocalSearchOptions {
  /// Most rounds (one round = one step in every DOF), in [1, 10000].
  int max_rounds = 100;
  /// Contour displacement in the left image that one initial step of a DOF
  /// aims at, px, in (0, 50] (the paper: about 3 px).
  double target_step_px = 3;
  /// Converged when every DOF's step is below this fraction of its initial
  /// step, in (0, 1] (1/8 of 3 px: steps below ~0.4 px).
  double min_step_fraction = 0.125;
  /// A DOF step that wins doubles, up to this multiple of the initial step,
  /// in [1, 64] (lets a DOF travel far; 1: steps only shrink).
  double max_step_growth = 4;
  /// Side of the square window of image shifts searched with every DOF step,
  /// px: a multiple of 8 in [8, 64], covered by 8x8 (16x16 when divisible by
  /// 16) response blocks; shifts -block_px/2 + [0, block_px). 8: the paper.
  int block_px = 8;
  /// Side of a window of image shifts searched once before the round-robin
  /// (coarse translation, as the global search's response patches give), px:
  /// 0 (off) or a multiple of 8 up to 128.
  int initial_window_px = 0;
  /// After converging, restart with full steps up to this many times, as
  /// long as the previous restart raised the score by more than
  /// restart_min_gain; in [0, 100].
  int max_restarts = 3;
  double restart_min_gain = 0.002;  ///< score units, >= 0
  /// Refine the rotation about the object's z axis (the mug's handle angle);
  /// false for rotationally symmetric objects (the paper skips it).
  bool refine_z_rotation = true;
  /// Rasterization of the contour in each camera (skip_outside_image must
  /// stay set: points outside the image cannot be looked up).
  RasterOptions raster;
  /// AVX2 for the 8x8 blocks when the CPU has it.
  bool use_simd = true;
  /// InvalidInput if a field is out of range or raster fails Check() or has
  /// skip_outside_image off.
  Status Check() const;
};

/// What RefinePose found.
struct LocalSearchResult {
  Pose X_LO = Pose::Identity();  ///< refined object pose in the left camera
  double score = 0;              ///< stereo response of X_LO, 0.5 (resp_L + resp_R), ~[0, 1]
  double initial_score = 0;      ///< stereo response of the initial pose
  int rounds = 0;                ///< rounds run
  int evaluations = 0;           ///< poses scored (each: 2 rasterizations and responses)
  int accepted_steps = 0;        ///< DOF steps that improved the score
  bool converged = false;        ///< steps shrank below min_step_fraction before max_rounds
  double elapsed_ms = 0;         ///< wall time of the call, ms
};

/// The stereo score 0.5 (resp_L + resp_R) of pose X_LO (see the file
/// comment). Errors: as RefinePose.
Result<double> StereoContourScore(const TriangleMesh& mesh, const EdgeLut& lut,
                                  const CameraIntrinsics& left, const CameraIntrinsics& right,
                                  const Pose& X_LR, const CnsImage& cns_left,
                                  const CnsImage& cns_right, const Pose& X_LO,
                                  const RasterOptions& raster = {});

/// Refines X_LO_initial by the local search of the file comment. `left` and
/// `right` are the cameras' calibrations (pinhole K used; width/height must
/// be set and equal the CNS images' sizes), X_LR the right camera's pose in
/// the left camera, cns_left/right the CNS images of the pair.
/// Errors: InvalidInput if options fail Check(), `lut` was built for another
/// mesh, the mesh has no vertices, an intrinsics' size differs from its CNS
/// image or fx, fy <= 0, or a pose is not finite, or the initial pose's
/// object centre is not in front of the left camera.
Result<LocalSearchResult> RefinePose(const TriangleMesh& mesh, const EdgeLut& lut,
                                     const CameraIntrinsics& left, const CameraIntrinsics& right,
                                     const Pose& X_LR, const CnsImage& cns_left,
                                     const CnsImage& cns_right, const Pose& X_LO_initial,
                                     const LocalSearchOptions& options = {});

}  // namespace autograsp::perception
