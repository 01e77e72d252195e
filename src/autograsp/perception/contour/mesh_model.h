#pragma once
/// Triangle meshes of known objects for contour rasterization (paper 000,
/// Sec. II-A): vertices, triangles with a per-triangle label (from OBJ
/// groups, e.g. the mug's "rim" disc of Fig. 1), and the precomputed edge list
/// with both adjacent faces. Frame O: the object frame the vertices are given
/// in (for models/objects: bottom centre, z up), metres.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "autograsp/common/status.h"

namespace autograsp::perception {

/// One edge of a TriangleMesh with its adjacent faces.
struct MeshEdge {
  std::array<int32_t, 2> v{{-1, -1}};  ///< endpoint vertex indices, v[0] < v[1]
  /// Adjacent triangle indices; face[1] == -1 for a boundary edge (one face).
  std::array<int32_t, 2> face{{-1, -1}};
  /// For each adjacent face, its vertex that is not on this edge (-1 if none).
  std::array<int32_t, 2> opposite{{-1, -1}};
  /// For each adjacent face, whether its CCW vertex order runs v[0] -> v[1]
  /// (for a consistently oriented closed mesh, forward[1] == !forward[0]).
  std::array<bool, 2> forward{{false, false}};
};

/// A triangle mesh: a const, shareable model (build once, e.g. by LoadObjMesh).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;          ///< p_OV, m
  std::vector<std::array<int32_t, 3>> triangles;  ///< vertex indices, CCW seen from outside
  std::vector<int32_t> labels;                    ///< per triangle, index into label_names
  std::vector<std::string> label_names;           ///< e.g. {"body", "rim", "handle"}
  std::vector<Eigen::Vector3d> face_normals;      ///< unit outward normal n_O per triangle
  /// Plane offset per triangle: n . p_OV for any of its vertices, m.
  std::vector<double> face_offsets;
  std::vector<MeshEdge> edges;  ///< every edge once
  int num_boundary_edges = 0;   ///< edges with one face (open surface)

  /// Index of a label name, or -1.
  int LabelIndex(const std::string& name) const;
};

/// Builds a TriangleMesh from vertices, triangles and labels (labels empty:
/// all 0 with the one name "default"; label_names empty: "label<i>"): face
/// normals and offsets, and the edge list (sorted by vertex pair).
/// Errors: InvalidInput if a vertex is not finite, a triangle index is out of
/// range, a triangle repeats a vertex or has (near) zero area (< 1e-18 m^2),
/// labels and triangles differ in size, a label is out of range, or an edge
/// has more than two faces (non-manifold). The message names `source` (a
/// file name or "mesh").
Result<TriangleMesh> BuildTriangleMesh(std::vector<Eigen::Vector3d> vertices,
                                       std::vector<std::array<int32_t, 3>> triangles,
                                       std::vector<int32_t> labels,
                                       std::vector<std::string> label_names,
                                       const std::string& source = "mesh");

/// The mesh without the triangles labelled `label` (e.g. the mug without its
/// "handle": the rotation-symmetric model of paper 000's global search).
/// Vertices used by no remaining triangle are dropped; labels keep their
/// names. Errors: NotFound if no label has that name; InvalidInput if no
/// triangle would remain, or as BuildTriangleMesh.
Result<TriangleMesh> MeshWithoutLabel(const TriangleMesh& mesh, const std::string& label);

/// The mesh of only the triangles labelled `label` (e.g. the mug's handle).
/// Errors as MeshWithoutLabel (InvalidInput if no triangle has the label).
Result<TriangleMesh> MeshWithOnlyLabel(const TriangleMesh& mesh, const std::string& label);

/// Loads a Wavefront OBJ mesh: `v x y z` (m), `f` with 1-based or negative
/// (relative) indices in the forms i, i/t, i//n, i/t/n (polygons of more than
/// three vertices are fan-triangulated), and `g name` / `o name` / `usemtl`
/// ignored except `g`, whose (first) name labels the following faces
/// (faces before any `g` get "default"). Other lines (vn, vt, s, mtllib, #)
/// are ignored. Then BuildTriangleMesh.
/// Errors: NotFound if the file cannot be opened; InvalidInput naming the
/// file and line: a malformed number, a non-finite vertex, a face with fewer
/// than three vertices or an out-of-range index, no faces at all, and the
/// BuildTriangleMesh errors (which name the file and, where known, the line).
Result<TriangleMesh> LoadObjMesh(const std::string& path);

/// Parses OBJ text as LoadObjMesh does; `source` names it in messages.
Result<TriangleMesh> ParseObjMesh(const std::string& text, const std::string& source);

}  // namespace autograsp::perception
