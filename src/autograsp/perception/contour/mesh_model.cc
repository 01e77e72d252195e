#include "autograsp/perception/contour/mesh_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

namespace autograsp::perception {
namespace {

// "file:line" if the triangle's source line is known, else "file, triangle i".
std::string Where(const std::string& source, const std::vector<int>* face_lines, size_t tri) {
  if (face_lines != nullptr && tri < face_lines->size()) {
    return source + ":" + std::to_string((*face_lines)[tri]);
  }
  return source + ", triangle " + std::to_string(tri);
}

Result<TriangleMesh> Build(std::vector<Eigen::Vector3d> vertices,
                           std::vector<std::array<int32_t, 3>> triangles,
                           std::vector<int32_t> labels, std::vector<std::string> label_names,
                           const std::string& source, const std::vector<int>* face_lines) {
  TriangleMesh m;
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      return InvalidInput(source + ": vertex " + std::to_string(i) + " is not finite");
    }
  }
  if (labels.empty()) {
    labels.assign(triangles.size(), 0);
    if (label_names.empty()) label_names.push_back("default");
  }
  if (labels.size() != triangles.size()) {
    return InvalidInput(source + ": " + std::to_string(labels.size()) + " labels for " +
                        std::to_string(triangles.size()) + " triangles");
  }
  int32_t max_label = -1;
  for (int32_t l : labels) max_label = std::max(max_label, l);
  for (int32_t i = static_cast<int32_t>(label_names.size()); i <= max_label; ++i) {
    label_names.push_back("label" + std::to_string(i));
  }
  const auto nv = static_cast<int64_t>(vertices.size());
  m.face_normals.reserve(triangles.size());
  m.face_offsets.reserve(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (int32_t idx : tri) {
      if (idx < 0 || idx >= nv) {
        return InvalidInput(Where(source, face_lines, t) + ": vertex index " + std::to_string(idx) +
                            " out of range [0, " + std::to_string(nv) + ")");
      }
    }
    if (labels[t] < 0) {
      return InvalidInput(Where(source, face_lines, t) + ": negative label " +
                          std::to_string(labels[t]));
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      return InvalidInput(Where(source, face_lines, t) + ": triangle repeats a vertex");
    }
    const Eigen::Vector3d& a = vertices[tri[0]];
    const Eigen::Vector3d n = (vertices[tri[1]] - a).cross(vertices[tri[2]] - a);
    if (0.5 * n.norm() < 1e-18) {
      return InvalidInput(Where(source, face_lines, t) + ": degenerate (zero-area) triangle");
    }
    const Eigen::Vector3d nu = n.normalized();
    m.face_normals.push_back(nu);
    m.face_offsets.push_back(nu.dot(a));
  }
  // Edge list: (v_lo, v_hi, face, opposite) half-edges sorted by vertex pair.
  struct HalfEdge {
    int32_t lo, hi, face, opposite;
    bool forward;
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int32_t a = tri[k], b = tri[(k + 1) % 3], o = tri[(k + 2) % 3];
      half.push_back({std::min(a, b), std::max(a, b), static_cast<int32_t>(t), o, a < b});
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.face < y.face);
  });
  for (size_t i = 0; i < half.size();) {
    size_t j = i + 1;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    if (j - i > 2) {
      return InvalidInput(Where(source, face_lines, half[i + 2].face) + ": non-manifold edge (" +
                          std::to_string(half[i].lo) + ", " + std::to_string(half[i].hi) +
                          ") has " + std::to_string(j - i) + " faces");
    }
    MeshEdge e;
    e.v = {half[i].lo, half[i].hi};
    e.face[0] = half[i].face;
    e.opposite[0] = half[i].opposite;
    e.forward[0] = half[i].forward;
    if (j - i == 2) {
      e.face[1] = half[i + 1].face;
      e.opposite[1] = half[i + 1].opposite;
      e.forward[1] = half[i + 1].forward;
    } else {
      ++m.num_boundary_edges;
    }
    m.edges.push_back(e);
    i = j;
  }
  m.vertices = std::move(vertices);
  m.triangles = std::move(triangles);
  m.labels = std::move(labels);
  m.label_names = std::move(label_names);
  return m;
}

bool ParseIndex(const std::string& token, int64_t num_vertices, int32_t* out) {
  const std::string head = token.substr(0, token.find('/'));
  if (head.empty()) return false;
  size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(head, &used);
  } catch (const std::exception&) {
    return false;
  }
  if (used != head.size() || v == 0) return false;
  const long long idx = v > 0 ? v - 1 : num_vertices + v;  // negative: relative to the end
  if (idx < 0 || idx >= num_vertices) return false;
  *out = static_cast<int32_t>(idx);
  return true;
}

}  // namespace

int TriangleMesh::LabelIndex(const std::string& name) const {
  for (size_t i = 0; i < label_names.size(); ++i) {
    if (label_names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// The triangles whose label is (keep == true) or is not (keep == false) `label`.
Result<TriangleMesh> SelectLabel(const TriangleMesh& mesh, const std::string& label, bool keep) {
  const int id = mesh.LabelIndex(label);
  if (id < 0) return NotFound("mesh has no label '" + label + "'");
  std::vector<int32_t> new_index(mesh.vertices.size(), -1);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int32_t, 3>> triangles;
  std::vector<int32_t> labels;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if ((mesh.labels[t] == id) != keep) continue;
    std::array<int32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const int32_t v = mesh.triangles[t][k];
      if (new_index[v] < 0) {
        new_index[v] = static_cast<int32_t>(vertices.size());
        vertices.push_back(mesh.vertices[v]);
      }
      tri[k] = new_index[v];
    }
    triangles.push_back(tri);
    labels.push_back(mesh.labels[t]);
  }
  if (triangles.empty()) {
    return InvalidInput(keep ? "no triangle is labelled '" + label + "'"
                             : "every triangle is labelled '" + label + "'");
  }
  return BuildTriangleMesh(std::move(vertices), std::move(triangles), std::move(labels),
                           mesh.label_names,
                           std::string(keep ? "mesh of '" : "mesh without '") + label + "'");
}

}  // namespace

Result<TriangleMesh> MeshWithoutLabel(const TriangleMesh& mesh, const std::string& label) {
  return SelectLabel(mesh, label, false);
}

Result<TriangleMesh> MeshWithOnlyLabel(const TriangleMesh& mesh, const std::string& label) {
  return SelectLabel(mesh, label, true);
}

Result<TriangleMesh> BuildTriangleMesh(std::vector<Eigen::Vector3d> vertices,
                                       std::vector<std::array<int32_t, 3>> triangles,
                                       std::vector<int32_t> labels,
                                       std::vector<std::string> label_names,
                                       const std::string& source) {
  return Build(std::move(vertices), std::move(triangles), std::move(labels), std::move(label_names),
               source, nullptr);
}

Result<TriangleMesh> ParseObjMesh(const std::string& text, const std::string& source) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int32_t, 3>> triangles;
  std::vector<int32_t> labels;
  std::vector<std::string> label_names;
  std::vector<int> face_lines;
  int current_label = -1;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = source + ":" + std::to_string(line_no);
    std::istringstream ls(line);
    std::string kw;
    if (!(ls >> kw) || kw[0] == '#') continue;
    if (kw == "v") {
      std::string tok[3];
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        if (!(ls >> tok[k])) return InvalidInput(where + ": vertex needs 3 coordinates");
        size_t used = 0;
        try {
          p[k] = std::stod(tok[k], &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != tok[k].size()) {
          return InvalidInput(where + ": malformed vertex coordinate '" + tok[k] + "'");
        }
      }
      if (!p.allFinite()) return InvalidInput(where + ": non-finite vertex");
      vertices.push_back(p);
    } else if (kw == "g") {
      std::string name;
      if (!(ls >> name)) name = "default";
      auto it = std::find(label_names.begin(), label_names.end(), name);
      current_label = static_cast<int>(it - label_names.begin());
      if (it == label_names.end()) label_names.push_back(name);
    } else if (kw == "f") {
      std::vector<int32_t> idx;
      std::string tok;
      while (ls >> tok) {
        int32_t i = 0;
        if (!ParseIndex(tok, static_cast<int64_t>(vertices.size()), &i)) {
          return InvalidInput(where + ": bad vertex index '" + tok + "' (" +
                              std::to_string(vertices.size()) + " vertices so far)");
        }
        idx.push_back(i);
      }
      if (idx.size() < 3) {
        return InvalidInput(where + ": face has " + std::to_string(idx.size()) +
                            " vertices, needs at least 3");
      }
      if (current_label < 0) {
        auto it = std::find(label_names.begin(), label_names.end(), "default");
        current_label = static_cast<int>(it - label_names.begin());
        if (it == label_names.end()) label_names.push_back("default");
      }
      for (size_t k = 1; k + 1 < idx.size(); ++k) {  // fan triangulation
        triangles.push_back({idx[0], idx[k], idx[k + 1]});
        labels.push_back(current_label);
        face_lines.push_back(line_no);
      }
    }
  }
  if (triangles.empty()) return InvalidInput(source + ": no faces");
  return Build(std::move(vertices), std::move(triangles), std::move(labels), std::move(label_names),
               source, &face_lines);
}

Result<TriangleMesh> LoadObjMesh(const std::string& path) {
  std::ifstream f(path);
  if (!f) return NotFound(path + ": cannot open mesh file");
  std::stringstream ss;
  ss << f.rdbuf();
  return ParseObjMesh(ss.str(), path);
}

}  // namespace autograsp::perception
