#pragma once
/// Global search for a known object in a stereo pair of CNS images (paper
/// 000 "Grab a Mug", Sec. III-C), the heuristic that gives the local search
/// (cns_local_search.h) its starting pose.
///
/// The object is assumed roughly upright: its z axis along a known "up"
/// direction in the left camera (the paper takes it from the robot's forward
/// kinematics). Its asymmetric part (the mug's handle) is removed, so that
/// one orientation suffices. Then, as the paper does:
///  1. Coarse: the left image is cut into patches of patch_width_px x
///     patch_height_px (64 x 48); for each patch the symmetric model is
///     placed at distance_steps points along the ray through the patch's
///     centre pixel, and for each such contour the responses of all the
///     image shifts that cover the patch are computed (8x8 / 16x16 blocks;
///     the same shift in both images is exact for a parallel rig). Each
///     (patch, distance) keeps its best shift: a peak. Departures for speed
///     (documented at the options): coarse_scale, the contour rasterized once
///     per ray and scaled for the other distances, right_checks; points
///     outside the image count as zeros unless coarse_raster says otherwise.
///  2. The best peaks, mutually at least candidate_separation_m apart (3D
///     object centres), are refined by the local search with the symmetric
///     model (no rotation about z).
///  3. Rotation: the full model (with handle) is scored at yaw_hypotheses
///     rotations about the object's z axis through its centre; the best one
///     starts
///  4. the full local search.
///  5. Verification (not in the paper): the refined pose is scored once more
///     with hidden-line removal (RasterOptions::remove_hidden): contour
///     points the mug hides from itself (the handle behind the body, the
///     inner floor behind the front wall) cannot be seen and would only lower
///     the response. This score is the detection's confidence; the candidate
///     with the largest one wins.
///  6. Handle rotations verified (not in the paper): step 3's next best
///     rotations are scored by verification at the refined pose turned about
///     the object's axis; a better one is refined again and kept
///     (yaw_verify_hypotheses).
/// Step 1 may be spread over several frames (the paper evaluates one or two
/// patches a frame): see CnsGlobalSearch::SearchPatches.
///
/// Frames: L left camera, R right camera (optical), O object (mesh frame:
/// bottom centre, z up, for models/objects). Metres, radians, pixels (px).
#include <memory>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/cns_local_search.h"
#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"

namespace autograsp::perception {

/// A stereo rig as the detector sees it (from a calibration).
struct StereoRig {
  CameraIntrinsics left, right;  ///< pinhole K and image size of each camera
  Pose X_LR = Pose::Identity();  ///< right camera frame in the left camera frame
};

/// The rig of a stereo calibration: camera 1 is the left camera. The
/// detector's camera model is an ideal pinhole, so the calibration must have
/// no distortion (calibrate with StereoCalibrationOptions::zero_radial_dist
/// and zero_tangent_dist, or undistort the images first). Errors:
/// InvalidInput naming the camera and coefficient if one is not zero, or if
/// the two image sizes differ.
Result<StereoRig> StereoRigFromCalibration(const StereoCalibration& calibration);

/// The detector's object model: the full mesh and its rotation-symmetric part,
/// each with its contour-edge table. Build once; const afterwards.
struct CnsObjectModel {
  TriangleMesh full, symmetric, asymmetric;  ///< asymmetric: the removed part alone (the handle)
  EdgeLut full_lut, symmetric_lut, asymmetric_lut;
  /// Bounding-box centre of the symmetric part, frame O, m: on its axis of
  /// symmetry (z_O), the point rotations of the handle are about.
  Vec3 centre_O = Vec3::Zero();
  double radius_m = 0;  ///< largest vertex distance of the full mesh from centre_O, m
  /// From `full`: the symmetric part drops the triangles labelled
  /// `asymmetric_label` ("" or a label the mesh lacks: an error). Errors:
  /// as MeshWithoutLabel and EdgeLut::Build.
  static Result<CnsObjectModel> Build(TriangleMesh full, const std::string& asymmetric_label);
};

/// Choices for RefineVerifiedPose (not in the paper): a pattern search on
/// the verification score itself. The full refinement (step 4) maximizes the
/// response of all contour points, hidden ones included, so its optimum is
/// not the verification score's; this moves the pose to a local maximum of
/// the score that is reported. DOFs: image shift in u and v (left camera, a
/// rotation about its centre), depth along the object centre's ray,
/// rotations about the object's x, y (and z) axes through its centre; each
/// step sized to move the outline by step px in the left image.
struct VerifyRefineOptions {
  /// Most verification scores evaluated (fixed z-buffers, a rasterization
  /// per camera each), in [0, 100000]; 0: no refinement.
  int max_evaluations = 0;
  /// First step, px of outline motion in the left image, in (0, 20]; the
  /// step halves down to min_step_px, in (0, initial_step_px].
  double initial_step_px = 1;
  double min_step_px = 0.25;
  /// Rounds over the DOFs at one step size while a round improves, in [1, 100].
  int rounds_per_step = 3;
  /// The self-occlusion z-buffers are made once per step size, over the
  /// contour's box widened by this much, px, in [0, 64].
  int buffer_margin_px = 8;
  bool refine_z_rotation = true;  ///< also the handle angle
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// Choices for the global search.
/// Occlusion tolerance of the verification score (not in the paper). Per
/// camera the score is the larger of two:
///  - sectors: the contour points are grouped into `sectors` sectors of
///    direction around the object centre's image, and the point-weighted mean
///    response of the best (sectors - drop_sectors) is taken, so that an
///    occluder hiding one side costs less (drop_sectors = 0: the plain mean
///    over all points);
///  - hidden from below: an object standing on the table in front hides the
///    lower part of the contour in the image (below a line across the object's
///    image, "below" along the image of the object's z axis). The lowest k of
///    the N points are left out, for every k up to max_hidden_below N, and the
///    best (mean response of the N - k points) - hidden_below_penalty k / N is
///    taken. max_hidden_below = 0 turns it off.
struct VerifyScoreOptions {
  int sectors = 8;                  ///< in [1, 64]
  int drop_sectors = 2;             ///< in [0, sectors)
  double max_hidden_below = 0;      ///< share of the points, in [0, 0.9]
  double hidden_below_penalty = 0;  ///< score per share hidden, in [0, 10]
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

struct GlobalSearchOptions {
  /// Patch size, px: multiples of 16 in [16, 256] (the paper: 64 x 48).
  int patch_width_px = 64, patch_height_px = 48;
  /// Distances of the object centre from the left camera centre along each
  /// patch's central ray, m: distance_steps values evenly spaced in inverse
  /// distance over [min_distance_m, max_distance_m] (evenly in image scale).
  double min_distance_m = 0.25, max_distance_m = 0.65;
  int distance_steps = 6;  ///< in [1, 64]
  /// Each ray's local maxima over the distance grid are bisected this many
  /// times (in [0, 8]; not in the paper): the hypotheses half a grid step
  /// nearer and farther, the best kept, then a quarter step, and so on, so
  /// that the contour's scale is matched to 1 / 2^b of a step at 2 b more
  /// hypotheses per maximum instead of 2^b times the grid.
  int distance_bisections = 2;
  /// Resolution of step 1: 1 = full (the paper); 2 or 4 = contours and CNS
  /// images at 1/2 or 1/4 resolution (HalveCnsImage once or twice): 4x or
  /// 16x fewer shifts and fewer points per contour; peaks are then found to
  /// 2 or 4 px, which the refinement absorbs (not in the paper).
  int coarse_scale = 4;
  /// 0: every shift is scored in both images (the stereo response). k > 0:
  /// every shift in the left image, then the right image only at the left
  /// window's k best local maxima (half the work; not in the paper).
  int right_checks = 4;
  /// Rasterization of the coarse contours, at the coarse resolution
  /// (skip_outside_image false: points outside the image count as zeros).
  RasterOptions coarse_raster = DefaultCoarseRaster();
  /// Peaks refined with the symmetric model (after suppression of those
  /// nearer than candidate_separation_m to a better one), in [1, 64].
  int max_candidates = 3;
  /// Of those, the best (by symmetric score) that get steps 3-5, in [1, max_candidates].
  int max_full_candidates = 2;
  double candidate_separation_m = 0.04;  ///< m, >= 0
  /// Peaks below this coarse stereo response are not refined, >= 0.
  double min_coarse_score = 0.05;
  /// Handle rotations scored (evenly over 2 pi), in [1, 360].
  int yaw_hypotheses = 36;
  /// Handle rotations verified (not in the paper): step 3's best rotation
  /// and its next best local maxima at least yaw_verify_separation_deg (in
  /// [0, 180]) from better ones, up to yaw_verify_hypotheses in all (in [1,
  /// yaw_hypotheses]); each is scored by verification at the refined pose
  /// turned about its axis, and the best one is kept (refined again if it is
  /// not step 3's). 1: step 3's best only.
  int yaw_verify_hypotheses = 4;
  double yaw_verify_separation_deg = 45;
  /// Refinement with the symmetric model (refine_z_rotation must be false).
  LocalSearchOptions symmetric_refine = DefaultSymmetricRefine();
  /// Refinement of the full model.
  LocalSearchOptions full_refine = DefaultFullRefine();
  /// Rasterization of the verification score (remove_hidden set by default).
  RasterOptions verify_raster = DefaultVerifyRaster();
  /// Occlusion tolerance of the verification score (VerifyScoreOptions).
  VerifyScoreOptions verify_score;
  /// Refinement of each candidate's pose on the verification score before it
  /// is reported (step 5; RefineVerifiedPose).
  VerifyRefineOptions verify_refine = DefaultVerifyRefine();
  /// Refined candidates whose z axis is more than this from "up", deg, in
  /// (0, 180], or whose centre is outside [min_distance_m, max_distance_m]
  /// (by more than 25 %), are dropped: the search assumes an upright object
  /// in that range (the refinement can wander off to an implausible pose that
  /// fits clutter).
  double max_tilt_deg = 25;
  bool use_simd = true;  ///< AVX2 response blocks when the CPU has it

  static RasterOptions DefaultCoarseRaster();
  static LocalSearchOptions DefaultSymmetricRefine();
  static LocalSearchOptions DefaultFullRefine();
  static RasterOptions DefaultVerifyRaster();
  static VerifyRefineOptions DefaultVerifyRefine();
  /// InvalidInput naming the field if one is out of range.
  Status Check() const;
};

/// The search's plausibility rule: the object's z axis within
/// options.max_tilt_deg of up_L (any non-zero length) and its centre (frame
/// L) within [0.75 min_distance_m, 1.25 max_distance_m] of the left camera.
bool IsPlausiblePose(const CnsObjectModel& model, const GlobalSearchOptions& options,
                     const Pose& X_LO, const Vec3& up_L);

/// One refined candidate.
struct GlobalSearchCandidate {
  Pose X_LO = Pose::Identity();  ///< final pose (object in left camera)
  double coarse_score = 0;       ///< stereo response of the coarse peak
  double symmetric_score = 0;    ///< after the symmetric refinement
  double refined_score = 0;      ///< after the full refinement (all contour points)
  /// Verification score of the full refinement's pose, before RefineVerifiedPose.
  double unrefined_score = 0;
  double score = 0;  ///< verification score of X_LO: the detection's confidence
};

/// What the global search found.
struct GlobalSearchResult {
  /// The best candidate (largest score); meaningless if candidates is empty.
  GlobalSearchCandidate best;
  std::vector<GlobalSearchCandidate> candidates;     ///< all refined, best first
  int patches = 0;                                   ///< patches searched
  int coarse_contours = 0;                           ///< (patch, distance) hypotheses scored
  double coarse_ms = 0;                              ///< step 1, wall time, ms
  double refine_ms = 0;                              ///< steps 2-5, ms
  double symmetric_ms = 0, yaw_ms = 0, full_ms = 0;  ///< parts of refine_ms: steps 2, 3, 4-5
};

/// The global search as a stateful object so that step 1 can be spread over
/// frames: SearchPatches scores some patches and keeps their peaks; Refine
/// runs steps 2-4 on the peaks kept so far. Keeps pointers to `model`,
/// which must outlive it. Not thread-safe.
class CnsGlobalSearch {
 public:
  /// Errors: InvalidInput if options fail Check(), a camera has fx, fy <= 0
  /// or no image size, the two sizes differ, or X_LR is not finite.
  static Result<CnsGlobalSearch> Create(const CnsObjectModel* model, const StereoRig& rig,
                                        const GlobalSearchOptions& options);
  /// Patches of the left image (row-major; partial patches at the right and
  /// bottom borders included).
  int num_patches() const;
  /// Step 1 for patches [first, first + count) (clipped to num_patches())
  /// on this pair, with the object's z axis along up_L (unit vector, left
  /// camera frame; normalized here). Errors: InvalidInput if a CNS image's
  /// size differs from the rig's or up_L is zero or not finite.
  Status SearchPatches(const CnsImage& cns_left, const CnsImage& cns_right, const Vec3& up_L,
                       int first, int count);
  /// Steps 2-5 on the peaks kept since the last Reset, on this pair.
  /// Errors: NotFound if no peak reached min_coarse_score or no refined
  /// candidate stayed plausible (max_tilt_deg); InvalidInput as SearchPatches.
  Result<GlobalSearchResult> Refine(const CnsImage& cns_left, const CnsImage& cns_right);
  /// Forgets the peaks (a new search).
  void Reset();
  int patches_searched() const { return patches_searched_; }

 private:
  struct Peak {
    Pose X_LO = Pose::Identity();
    double score = 0;
  };
  CnsGlobalSearch() = default;
  const CnsObjectModel* model_ = nullptr;
  StereoRig rig_;
  GlobalSearchOptions options_;
  std::vector<Peak> peaks_;
  Vec3 up_L_ = Vec3::UnitZ();  // the last SearchPatches' up direction (unit)
  int patches_searched_ = 0, coarse_contours_ = 0;
  double coarse_ms_ = 0;
};

/// The verification score of step 5 for pose X_LO: per camera, the full
/// model's contour with `raster` (hidden-line removal by default), scored with
/// the occlusion tolerance of `score` (VerifyScoreOptions); the mean of the
/// two cameras. Errors: InvalidInput for `score` failing Check(), CNS sizes
/// that differ from the rig, or as RasterizeContour.
Result<double> VerifiedStereoScore(const CnsObjectModel& model, const StereoRig& rig,
                                   const CnsImage& cns_left, const CnsImage& cns_right,
                                   const Pose& X_LO, const RasterOptions& raster,
                                   const VerifyScoreOptions& score);

/// What RefineVerifiedPose found.
struct VerifyRefineResult {
  Pose X_LO = Pose::Identity();  ///< refined pose (the start if nothing verified higher)
  double score = 0;              ///< VerifiedStereoScore of X_LO, >= initial_score
  double initial_score = 0;      ///< VerifiedStereoScore of the start
  int evaluations = 0;           ///< scores with fixed z-buffers evaluated
};

/// Refines X_LO_initial by the pattern search of VerifyRefineOptions on
/// VerifiedStereoScore(raster, score): coordinate steps of
/// +-step in every DOF, the first improvement taken, the step halved when a
/// round gains nothing. The self-occlusion z-buffers (raster.remove_hidden)
/// are held fixed while the step size is; the final pose is kept only if its
/// exact score is larger than the start's. Errors: as VerifiedStereoScore, or
/// InvalidInput if options fail Check().
Result<VerifyRefineResult> RefineVerifiedPose(const CnsObjectModel& model, const StereoRig& rig,
                                              const CnsImage& cns_left, const CnsImage& cns_right,
                                              const Pose& X_LO_initial, const RasterOptions& raster,
                                              const VerifyScoreOptions& score,
                                              const VerifyRefineOptions& options);

/// The whole search on one pair: every patch, then Refine.
Result<GlobalSearchResult> GlobalSearch(const CnsObjectModel& model, const StereoRig& rig,
                                        const CnsImage& cns_left, const CnsImage& cns_right,
                                        const Vec3& up_L, const GlobalSearchOptions& options = {});

}  // namespace autograsp::perception
