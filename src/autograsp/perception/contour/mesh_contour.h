#pragma once
/// Mesh contour rasterization (paper 000, Sec. II-A): a triangle mesh, a
/// camera calibration and a hypothetical object pose give the 2D contour the
/// contour response (eq. 1-5) is evaluated on: one point per contour edge
/// (its projected midpoint, as the paper does, or points spaced along it)
/// with the image direction normal to the projected edge.
///
/// Contour edges are chosen as in mesh_edge_lut.h (silhouette, label and
/// boundary edges; back-face based only, no global occlusion / hidden-line
/// removal, as in the paper), through the precomputed EdgeLut.
/// Cost: about 3 us per pose and camera for the 1412-triangle mug with AVX2
/// (docs/mug_detection.md, "Rasterization"); the kernels are in
/// mesh_contour_internal.h.
/// Frames: O object, C camera (optical: z forward, x right, y down); pixels
/// (u, v), u right, v down, px.
#include <Eigen/Core>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/contour/mesh_edge_lut.h"
#include "autograsp/perception/contour/mesh_model.h"

namespace autograsp::perception {

/// One point of a rasterized contour (sub-pixel; cns_response.h's
/// ContourPoint is the integer-pixel input of the response: round px).
struct MeshContourPoint {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();  ///< image position (u, v), px
  /// Direction of the contour normal in the image, rad in (-pi, pi]: 0 = +u,
  /// increasing towards +v (atan2(n_v, n_u)). Silhouette and boundary edges:
  /// pointing away from the object (away from the front-facing adjacent
  /// face); label edges: towards the face with the larger label index.
  double normal_angle_rad = 0;
  /// The same direction as a unit vector (cos, sin of normal_angle_rad).
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  /// Inverse depth 1 / z_C of the point on its 3D edge, 1/m (linear along
  /// the projected edge, so no division is needed to make it).
  double inv_depth_per_m = 0;
  /// Depth z_C of the point, m.
  double depth_m() const { return 1.0 / inv_depth_per_m; }
};

/// Choices for RasterizeContour.
struct RasterOptions {
  /// 0: one point per contour edge at the midpoint of its projected
  /// endpoints (the paper). > 0: ceil(length / spacing) points evenly spaced
  /// along each projected edge (at fractions (k + 1/2) / count), px; needs
  /// the intrinsics' width and height > 0.
  double point_spacing_px = 0;
  /// Apply the calibration's distortion (k1, k2, p1, p2, k3) when projecting
  /// the endpoints. Off by default: the paper projects with the pinhole only.
  bool apply_distortion = false;
  /// Fill MeshContourPoint::normal_angle_rad (an atan2 per edge); false
  /// leaves it 0 and only the unit `normal` is set (what the response needs).
  bool normal_angles = true;
  /// Add label edges (faces of different labels, both front-facing).
  bool label_edges = true;
  /// Skip points outside [0, width) x [0, height) (the paper skips midpoints
  /// outside the image); needs the intrinsics' width and height > 0. If
  /// false, points outside the image are kept up to max(width, height) px
  /// beyond each border (farther ones are dropped, so that an edge with an
  /// endpoint just beyond min_depth_m, which projects arbitrarily far, adds
  /// a bounded number of points); without an image size only midpoints can
  /// be made, and all are kept.
  bool skip_outside_image = true;
  /// Edges with an endpoint at depth z_C below this are skipped, m, > 0.
  double min_depth_m = 1e-3;
  /// Hidden-line removal (global self-occlusion; the paper leaves it out):
  /// points behind a front-facing triangle of the mesh itself, by more than
  /// hidden_tolerance_m at their pixel of a z-buffer of the mesh, are dropped.
  /// Costs a z-buffer rasterization of the mesh per call (about 0.1 ms for
  /// the mug), so it is meant for scoring a final pose, not for searching.
  /// Needs the intrinsics' width and height > 0.
  bool remove_hidden = false;
  double hidden_tolerance_m = 0.003;  ///< m, > 0
  /// InvalidInput if a field is out of range (spacing < 0 or not finite,
  /// min_depth_m <= 0, hidden_tolerance_m <= 0).
  Status Check() const;
};

/// A z-buffer of a mesh seen by a camera over a rectangle of pixels: the
/// nearest depth z_C (m) of the mesh's front-facing triangles at each pixel
/// centre (pinhole projection, no distortion); +infinity where none is.
struct DepthBuffer {
  int u0 = 0, v0 = 0;          ///< top-left pixel of the rectangle, px
  int width = 0, height = 0;   ///< size of the rectangle, px
  std::vector<float> depth_m;  ///< width * height depths, row-major, m
  /// Depth at pixel (u, v), +infinity outside the rectangle.
  float At(int u, int v) const;
};

/// Renders the z-buffer of `mesh` at X_CO over [u0, u0 + width) x [v0, v0 +
/// height) (vertices nearer than min_depth_m drop their triangles). Errors:
/// InvalidInput if the rectangle is empty or above 2^24 pixels, X_CO is not
/// finite or fx, fy <= 0.
Result<DepthBuffer> RenderDepthBuffer(const TriangleMesh& mesh, const CameraIntrinsics& intrinsics,
                                      const Pose& X_CO, int u0, int v0, int width, int height,
                                      double min_depth_m = 1e-3);

/// Drops the points that lie behind `buffer` by more than tolerance_m at
/// their nearest pixel (depth_m > buffer + tolerance); points outside the
/// buffer's rectangle are kept. Order is kept.
void RemoveHiddenPoints(const DepthBuffer& buffer, double tolerance_m,
                        std::vector<MeshContourPoint>* points);

/// Rasterizes the contour of `mesh` at pose X_CO (object in camera) seen by
/// a camera with `intrinsics`: contour edges from `lut` (candidates for the
/// camera centre p_OC = X_CO^-1 * 0, each tested exactly; all edges if the
/// camera is nearer than the table covers), projected, one or more points
/// per edge in edge order. The result equals RasterizeContourBruteForce.
/// Errors: InvalidInput if `options` fail Check(), X_CO is not finite, K's
/// fx or fy is not positive, skip_outside_image, point_spacing_px > 0 or
/// remove_hidden is set without an image size, or `lut` was built for another
/// mesh (EdgeLut::Matches: the same edge and triangle counts; a different
/// mesh with equal counts is not detected).
Result<std::vector<MeshContourPoint>> RasterizeContour(const TriangleMesh& mesh, const EdgeLut& lut,
                                                       const CameraIntrinsics& intrinsics,
                                                       const Pose& X_CO,
                                                       const RasterOptions& options = {});

/// The same, testing every edge of the mesh (the paper's "go through all
/// edges"; the baseline for the table). Errors as RasterizeContour.
Result<std::vector<MeshContourPoint>> RasterizeContourBruteForce(const TriangleMesh& mesh,
                                                                 const CameraIntrinsics& intrinsics,
                                                                 const Pose& X_CO,
                                                                 const RasterOptions& options = {});

}  // namespace autograsp::perception
