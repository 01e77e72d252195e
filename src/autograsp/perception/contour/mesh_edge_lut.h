#pragma once
/// Contour-edge selection and its precomputed look-up table (paper 000,
/// Sec. II-A): which mesh edges form the contour depends only on the camera
/// centre's position relative to the object, not on the camera's orientation,
/// so the candidate edges are tabulated over a 3D grid of camera positions in
/// the object frame O: a cube map of viewing directions (direction of p_OC)
/// times bins of inverse distance 1 / |p_OC|.
///
/// A face is front-facing from camera centre p_OC iff n . p_OC - offset > 0
/// (n its unit outward normal, offset = n . p for a point p of the face).
/// Contour edges: silhouette edges (one adjacent face front-facing, the other
/// not), label edges (both faces front-facing, different labels) and boundary
/// edges (one face only: always). Global occlusion is not considered (as in
/// the paper): a silhouette edge hidden behind another part of the object is
/// still a contour edge.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/perception/contour/mesh_model.h"

namespace autograsp::perception {

/// Grid of the edge look-up table.
struct EdgeLutOptions {
  /// Cube-map cells along each side of each of the 6 cube faces, >= 1
  /// (16: 1536 directions, each cell about 7 degrees wide).
  int cells_per_face = 16;
  /// Bins of inverse camera distance 1/|p_OC| in [0, 1/min_camera_distance_m], >= 1.
  int distance_bins = 4;
  /// Nearest camera distance |p_OC| the table covers, m, > 0. Nearer cameras
  /// are handled by testing every edge (still exact, only slower).
  double min_camera_distance_m = 0.15;
  /// InvalidInput if a field is out of range.
  Status Check() const;
};

/// One mesh edge as contour selection reads it (EdgeLut::edge_records()):
/// its faces, endpoints and the facing-independent flags, in 20 bytes.
struct EdgeRecord {
  /// Flag bits of `code`.
  static constexpr uint8_t kBoundary = 1;      ///< only one face
  static constexpr uint8_t kLabelsDiffer = 2;  ///< faces of different labels
  static constexpr uint8_t kLabel1Larger = 4;  ///< label of face[1] > label of face[0]
  static constexpr uint8_t kForward0 = 8;      ///< MeshEdge::forward[0]
  static constexpr uint8_t kForward1 = 16;     ///< MeshEdge::forward[1]
  int32_t face0 = -1;                          ///< MeshEdge::face[0]
  int32_t face1 = -1;                          ///< MeshEdge::face[1]; a boundary edge repeats face0
  int32_t va = -1;                             ///< MeshEdge::v[0]
  int32_t vb = -1;                             ///< MeshEdge::v[1]
  uint8_t code = 0;                            ///< the k* bits
  /// The record of mesh.edges[e].
  static EdgeRecord Of(const TriangleMesh& mesh, const MeshEdge& e);
};

/// The mesh's face planes as structure of arrays (for the SIMD facing test):
/// face t is front-facing from p_OC iff
/// ((nx[t] px + ny[t] py) + nz[t] pz) - offset[t] > 0, evaluated in this order.
struct FacePlanes {
  std::vector<double> nx, ny, nz;  ///< unit outward normal, frame O
  std::vector<double> offset;      ///< n . p for a point p of the face, m
};

/// For each grid cell, the edges that are contour edges for some camera
/// centre in the cell (conservative: exact bounds of each face's orientation
/// over the cell's angular radius and distance range, plus a 1e-9 margin).
/// Built for one mesh; const and shareable after Build.
class EdgeLut {
 public:
  /// Precomputes the table for `mesh` (about 0.1 s for the 1412-triangle mug
  /// with the default grid; about 10 MB). Errors: InvalidInput if `options`
  /// fail Check() or the mesh has no edges or 2^29 or more.
  static Result<EdgeLut> Build(const TriangleMesh& mesh, const EdgeLutOptions& options = {});

  /// The candidate edges (indices into mesh.edges, increasing) for camera
  /// centre p_OC (m, frame O) as [*begin, *end). Returns false (and leaves
  /// the pointers alone) if p_OC is nearer than min_camera_distance_m or not
  /// finite: then every edge is a candidate.
  bool Lookup(const Eigen::Vector3d& p_OC, const int32_t** begin, const int32_t** end) const;

  /// True if this table was built for a mesh with these edge and triangle counts.
  bool Matches(const TriangleMesh& mesh) const {
    return mesh.edges.size() == num_edges_ && mesh.triangles.size() == num_triangles_;
  }
  int num_cells() const { return static_cast<int>(offsets_.size()) - 1; }
  /// Mean number of candidate edges per cell.
  double mean_candidates() const;
  const EdgeLutOptions& options() const { return options_; }
  /// One EdgeRecord per mesh edge, in mesh.edges order.
  const std::vector<EdgeRecord>& edge_records() const { return records_; }
  /// The mesh's face planes (copied, not recomputed: the facing test gives
  /// the same answers as from the mesh's own arrays).
  const FacePlanes& face_planes() const { return face_planes_; }

 private:
  EdgeLutOptions options_;
  size_t num_edges_ = 0, num_triangles_ = 0;
  std::vector<uint32_t> offsets_;  // per cell, into edges_; size num_cells + 1
  std::vector<int32_t> edges_;
  std::vector<EdgeRecord> records_;
  FacePlanes face_planes_;
};

/// Whether triangle `face` of `mesh` is front-facing from camera centre p_OC (m, frame O).
inline bool IsFrontFacing(const TriangleMesh& mesh, int32_t face, const Eigen::Vector3d& p_OC) {
  return mesh.face_normals[face].dot(p_OC) - mesh.face_offsets[face] > 0;
}

/// Whether edge `e` of `mesh` is a contour edge from camera centre p_OC (see
/// the file comment); label edges only if `label_edges`.
bool IsContourEdge(const TriangleMesh& mesh, const MeshEdge& e, const Eigen::Vector3d& p_OC,
                   bool label_edges = true);

/// Indices (increasing) of the contour edges of `mesh` from camera centre
/// p_OC (m, frame O): the candidates of `lut` tested exactly, or every edge
/// if `lut` is null or does not cover p_OC. Throws std::invalid_argument if
/// `lut` was built for another mesh (a caller's bug).
std::vector<int32_t> FindContourEdges(const TriangleMesh& mesh, const EdgeLut* lut,
                                      const Eigen::Vector3d& p_OC, bool label_edges = true);

}  // namespace autograsp::perception
