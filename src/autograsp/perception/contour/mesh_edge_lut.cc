#include "autograsp/perception/contour/mesh_edge_lut.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autograsp::perception {
namespace {

constexpr double kMargin = 1e-9;  // slack on face-orientation bounds, dimensionless
constexpr double kPi = 3.14159265358979323846;

// Cube-map face and cell of a non-zero direction d; face = 2 * axis + (d[axis] < 0).
int DirectionCell(const Eigen::Vector3d& d, int n) {
  int axis = 0;
  if (std::abs(d.y()) > std::abs(d[axis])) axis = 1;
  if (std::abs(d.z()) > std::abs(d[axis])) axis = 2;
  const double m = std::abs(d[axis]);
  const double s = d[(axis + 1) % 3] / m, t = d[(axis + 2) % 3] / m;
  const int i = std::clamp(static_cast<int>((s + 1) * 0.5 * n), 0, n - 1);
  const int j = std::clamp(static_cast<int>((t + 1) * 0.5 * n), 0, n - 1);
  const int face = 2 * axis + (d[axis] < 0 ? 1 : 0);
  return (face * n + i) * n + j;
}

// Unit direction of cube-map face `face` at face coordinates (s, t) in [-1, 1].
Eigen::Vector3d FaceDirection(int face, double s, double t) {
  const int axis = face / 2;
  Eigen::Vector3d d;
  d[axis] = (face % 2 == 0) ? 1.0 : -1.0;
  d[(axis + 1) % 3] = s;
  d[(axis + 2) % 3] = t;
  return d.normalized();
}

}  // namespace

Status EdgeLutOptions::Check() const {
  if (cells_per_face < 1 || cells_per_face > 256) {
    return InvalidInput("EdgeLutOptions.cells_per_face must be in [1, 256], got " +
                        std::to_string(cells_per_face));
  }
  if (distance_bins < 1 || distance_bins > 256) {
    return InvalidInput("EdgeLutOptions.distance_bins must be in [1, 256], got " +
                        std::to_string(distance_bins));
  }
  if (!(min_camera_distance_m > 0) || !std::isfinite(min_camera_distance_m)) {
    return InvalidInput("EdgeLutOptions.min_camera_distance_m must be a positive finite distance");
  }
  return Status::Ok();
}

EdgeRecord EdgeRecord::Of(const TriangleMesh& mesh, const MeshEdge& e) {
  EdgeRecord r;
  r.face0 = e.face[0];
  r.va = e.v[0];
  r.vb = e.v[1];
  const bool boundary = e.face[1] < 0;
  r.face1 = boundary ? e.face[0] : e.face[1];
  const int32_t l0 = mesh.labels[r.face0], l1 = mesh.labels[r.face1];
  r.code = static_cast<uint8_t>((boundary ? kBoundary : 0) | (l0 != l1 ? kLabelsDiffer : 0) |
                                (l1 > l0 ? kLabel1Larger : 0) | (e.forward[0] ? kForward0 : 0) |
                                (e.forward[1] ? kForward1 : 0));
  return r;
}

bool IsContourEdge(const TriangleMesh& mesh, const MeshEdge& e, const Eigen::Vector3d& p_OC,
                   bool label_edges) {
  if (e.face[1] < 0) return true;  // boundary edge
  const bool f0 = IsFrontFacing(mesh, e.face[0], p_OC);
  const bool f1 = IsFrontFacing(mesh, e.face[1], p_OC);
  if (f0 != f1) return true;
  return label_edges && f0 && mesh.labels[e.face[0]] != mesh.labels[e.face[1]];
}

Result<EdgeLut> EdgeLut::Build(const TriangleMesh& mesh, const EdgeLutOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  if (mesh.edges.empty()) return InvalidInput("EdgeLut::Build: mesh has no edges");
  if (mesh.edges.size() >= (size_t{1} << 29)) {
    return InvalidInput("EdgeLut::Build: more than 2^29 edges (" +
                        std::to_string(mesh.edges.size()) + ")");
  }
  EdgeLut lut;
  lut.options_ = options;
  lut.num_edges_ = mesh.edges.size();
  lut.num_triangles_ = mesh.triangles.size();
  lut.records_.reserve(mesh.edges.size());
  for (const MeshEdge& e : mesh.edges) lut.records_.push_back(EdgeRecord::Of(mesh, e));
  FacePlanes& fp = lut.face_planes_;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    fp.nx.push_back(mesh.face_normals[t].x());
    fp.ny.push_back(mesh.face_normals[t].y());
    fp.nz.push_back(mesh.face_normals[t].z());
    fp.offset.push_back(mesh.face_offsets[t]);
  }
  const int n = options.cells_per_face, bins = options.distance_bins;
  const double t_max = 1.0 / options.min_camera_distance_m;  // 1/m
  const size_t nf = mesh.triangles.size();
  std::vector<double> nd_min(nf), nd_max(nf);
  std::vector<char> may_front(nf), may_back(nf);
  lut.offsets_.reserve(6 * n * n * bins + 1);
  lut.offsets_.push_back(0);
  for (int face = 0; face < 6; ++face) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        // Cell centre and angular radius (the farthest corner: the cell is a
        // geodesic quadrilateral, so distance from its centre peaks at a corner).
        const auto st = [n](int k) { return -1.0 + 2.0 * k / n; };
        const Eigen::Vector3d c = FaceDirection(face, st(i) + 1.0 / n, st(j) + 1.0 / n);
        double alpha = 0;
        for (int ci = 0; ci < 2; ++ci) {
          for (int cj = 0; cj < 2; ++cj) {
            const double dot =
                std::clamp(c.dot(FaceDirection(face, st(i + ci), st(j + cj))), -1.0, 1.0);
            alpha = std::max(alpha, std::acos(dot));
          }
        }
        alpha += 1e-9;
        // Range of n . d over the cap of directions d.
        for (size_t f = 0; f < nf; ++f) {
          const double theta = std::acos(std::clamp(mesh.face_normals[f].dot(c), -1.0, 1.0));
          nd_max[f] = std::cos(std::max(0.0, theta - alpha));
          nd_min[f] = std::cos(std::min(kPi, theta + alpha));
        }
        for (int b = 0; b < bins; ++b) {
          const double t0 = t_max * b / bins, t1 = t_max * (b + 1) / bins;
          // Front-facing iff g = n . d - offset * t > 0 (t = 1/|p_OC|).
          for (size_t f = 0; f < nf; ++f) {
            const double h = mesh.face_offsets[f];
            const double ht_lo = std::min(h * t0, h * t1), ht_hi = std::max(h * t0, h * t1);
            may_front[f] = nd_max[f] - ht_lo > -kMargin;
            may_back[f] = nd_min[f] - ht_hi < kMargin;
          }
          for (size_t e = 0; e < mesh.edges.size(); ++e) {
            const MeshEdge& me = mesh.edges[e];
            bool take = me.face[1] < 0;
            if (!take) {
              const int a = me.face[0], o = me.face[1];
              take = (may_front[a] && may_back[o]) || (may_back[a] && may_front[o]) ||
                     (may_front[a] && may_front[o] && mesh.labels[a] != mesh.labels[o]);
            }
            if (take) lut.edges_.push_back(static_cast<int32_t>(e));
          }
          lut.offsets_.push_back(static_cast<uint32_t>(lut.edges_.size()));
        }
      }
    }
  }
  return lut;
}

bool EdgeLut::Lookup(const Eigen::Vector3d& p_OC, const int32_t** begin,
                     const int32_t** end) const {
  const double r = p_OC.norm();
  if (!(r >= options_.min_camera_distance_m) || !std::isfinite(r)) return false;
  const int bins = options_.distance_bins;
  const double t = 1.0 / r;
  const int b = std::min(bins - 1, static_cast<int>(t * options_.min_camera_distance_m * bins));
  const int cell = DirectionCell(p_OC, options_.cells_per_face) * bins + b;
  *begin = edges_.data() + offsets_[cell];
  *end = edges_.data() + offsets_[cell + 1];
  return true;
}

double EdgeLut::mean_candidates() const {
  return num_cells() > 0 ? static_cast<double>(edges_.size()) / num_cells() : 0.0;
}

std::vector<int32_t> FindContourEdges(const TriangleMesh& mesh, const EdgeLut* lut,
                                      const Eigen::Vector3d& p_OC, bool label_edges) {
  std::vector<int32_t> out;
  const int32_t *begin = nullptr, *end = nullptr;
  if (lut != nullptr) {
    if (!lut->Matches(mesh)) {
      throw std::invalid_argument("FindContourEdges: the EdgeLut was built for another mesh (" +
                                  std::to_string(mesh.edges.size()) + " edges here)");
    }
    if (lut->Lookup(p_OC, &begin, &end)) {
      for (const int32_t* e = begin; e != end; ++e) {
        if (IsContourEdge(mesh, mesh.edges[*e], p_OC, label_edges)) out.push_back(*e);
      }
      return out;
    }
  }
  for (size_t e = 0; e < mesh.edges.size(); ++e) {
    if (IsContourEdge(mesh, mesh.edges[e], p_OC, label_edges))
      out.push_back(static_cast<int32_t>(e));
  }
  return out;
}

}  // namespace autograsp::perception
