#include "autograsp/perception/contour/mesh_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

namespace ag = autograsp;
using ag::perception::LoadObjMesh;
using ag::perception::ParseObjMesh;
using ag::perception::TriangleMesh;

namespace {

const std::string kRoot = AUTOGRASP_SOURCE_DIR;

// Signed volume enclosed by the triangles of `label` (-1: all), m^3.
double SignedVolume(const TriangleMesh& m, int label = -1) {
  double v = 0;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (label >= 0 && m.labels[t] != label) continue;
    const auto& tri = m.triangles[t];
    v += m.vertices[tri[0]].dot(m.vertices[tri[1]].cross(m.vertices[tri[2]])) / 6.0;
  }
  return v;
}

TEST(MeshModel, MugIsClosedLabelledAndOutwardOriented) {
  auto r = LoadObjMesh(kRoot + "/models/objects/mug.obj");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const TriangleMesh& m = r.value();
  EXPECT_GE(m.triangles.size(), 1000u);
  EXPECT_LE(m.triangles.size(), 3000u);
  EXPECT_EQ(m.num_boundary_edges, 0);
  for (const auto& e : m.edges) EXPECT_GE(e.face[1], 0);
  ASSERT_EQ(m.label_names.size(), 3u);
  const int body = m.LabelIndex("body"), rim = m.LabelIndex("rim"), handle = m.LabelIndex("handle");
  ASSERT_GE(body, 0);
  ASSERT_GE(rim, 0);
  ASSERT_GE(handle, 0);
  // The handle is its own closed bent box: volume ~ thickness * width * pi * R_arc.
  EXPECT_NEAR(SignedVolume(m, handle), 0.008 * 0.012 * M_PI * 0.030, 2e-7);
  // Body + rim: the hollow cylinder with a floor (64-gon, so slightly less than a circle).
  const double cup = M_PI * (0.04 * 0.04 * 0.095 - 0.036 * 0.036 * (0.095 - 0.006));
  EXPECT_NEAR(SignedVolume(m) - SignedVolume(m, handle), cup, 0.01 * cup);
  // Bounding box: radius 0.04 (handle out to 0.072 in +x), height 0.095, bottom at z = 0.
  double zmin = 1, zmax = -1, xmax = -1;
  for (const auto& v : m.vertices) {
    zmin = std::min(zmin, v.z());
    zmax = std::max(zmax, v.z());
    xmax = std::max(xmax, v.x());
  }
  EXPECT_NEAR(zmin, 0.0, 1e-9);
  EXPECT_NEAR(zmax, 0.095, 1e-9);
  EXPECT_NEAR(xmax, 0.038 + 0.030 + 0.004, 1e-6);
  // Rim faces point up, with label edges to the body on both circles.
  int rim_body_edges = 0;
  for (const auto& e : m.edges) {
    const int l0 = m.labels[e.face[0]], l1 = m.labels[e.face[1]];
    if ((l0 == rim) != (l1 == rim)) ++rim_body_edges;
  }
  EXPECT_EQ(rim_body_edges, 2 * 64);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (m.labels[t] == rim) {
      EXPECT_NEAR(m.face_normals[t].z(), 1.0, 1e-9);
    }
  }
}

TEST(MeshModel, PencilIsClosed) {
  auto r = LoadObjMesh(kRoot + "/models/objects/pencil.obj");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const TriangleMesh& m = r.value();
  EXPECT_EQ(m.num_boundary_edges, 0);
  EXPECT_EQ(m.triangles.size(), 24u);
  EXPECT_GE(m.LabelIndex("tip"), 0);
  // Hexagon area 3*sqrt(3)/2 r^2, prism 0.16 m + cone 0.02 m / 3.
  const double hex = 1.5 * std::sqrt(3.0) * 0.0035 * 0.0035;
  EXPECT_NEAR(SignedVolume(m), hex * (0.16 + 0.02 / 3), 1e-9);
}

TEST(MeshModel, ObjFeaturesAndEdges) {
  // A square (quad, fan-triangulated), relative indices and v/t/n forms.
  const std::string obj =
      "# comment\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "g top\nf 1/1/1 2//1 -2 -1\n";
  auto r = ParseObjMesh(obj, "square.obj");
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const TriangleMesh& m = r.value();
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.label_names.at(0), "top");
  EXPECT_EQ(m.edges.size(), 5u);  // 4 boundary + the diagonal
  EXPECT_EQ(m.num_boundary_edges, 4);
  EXPECT_NEAR(m.face_normals[0].z(), 1.0, 1e-12);
  for (const auto& e : m.edges) {
    EXPECT_LT(e.v[0], e.v[1]);
    if (e.face[1] >= 0) {  // the diagonal (0, 2): opposites are 1 and 3
      EXPECT_EQ(e.v[0], 0);
      EXPECT_EQ(e.v[1], 2);
      EXPECT_EQ(e.opposite[0] + e.opposite[1], 4);
    }
  }
}

void ExpectError(const std::string& obj, const std::string& needle) {
  auto r = ParseObjMesh(obj, "bad.obj");
  ASSERT_FALSE(r.ok()) << "expected an error containing '" << needle << "'";
  EXPECT_EQ(r.status().code(), ag::StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find(needle), std::string::npos) << r.status().message();
}

TEST(MeshModel, ObjErrorsNameFileAndLine) {
  ExpectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "bad.obj:4: bad vertex index '4'");
  ExpectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "bad.obj:4: bad vertex index '0'");
  ExpectError("v 0 0 0\nv 1 nan 0\n", "bad.obj:2: non-finite vertex");
  ExpectError("v 0 0 0\nv 1 x 0\n", "bad.obj:2: malformed vertex coordinate 'x'");
  ExpectError("v 0 0 0\nv 1 0\n", "bad.obj:2: vertex needs 3 coordinates");
  ExpectError("v 0 0 0\nv 1 0 0\nf 1 2\n", "bad.obj:3: face has 2 vertices");
  ExpectError("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "bad.obj:4: degenerate");
  ExpectError("v 0 0 0\nv 1 0 0\nf 1 2 1\n", "bad.obj:3: triangle repeats a vertex");
  ExpectError("v 0 0 0\n", "bad.obj: no faces");
  // Three triangles on one edge (1, 2): non-manifold, reported at the third one's line.
  ExpectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n",
              "bad.obj:8: non-manifold edge (0, 1) has 3 faces");
  auto missing = LoadObjMesh("/nonexistent/mesh.obj");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), ag::StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("/nonexistent/mesh.obj"), std::string::npos);
}

TEST(MeshModel, BuildChecksIndicesAndLabels) {
  std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  auto bad = ag::perception::BuildTriangleMesh(v, {{0, 1, 3}}, {}, {});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("mesh, triangle 0"), std::string::npos);
  auto size = ag::perception::BuildTriangleMesh(v, {{0, 1, 2}}, {0, 0}, {});
  EXPECT_FALSE(size.ok());
  auto ok = ag::perception::BuildTriangleMesh(v, {{0, 1, 2}}, {2}, {"a"});
  ASSERT_TRUE(ok.ok()) << ok.status().ToString();
  EXPECT_EQ(ok->label_names.size(), 3u);
  EXPECT_EQ(ok->label_names[2], "label2");
}

}  // namespace
