// TrialReplay::WriteGltf: the replay as an animated binary glTF 2.0 scene,
// written with tinygltf (Debian libtinygltf-dev; header-only, implemented here,
// without its image codecs: the scene has no textures).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "autograsp/common/files.h"
#include "autograsp/sim/replay_mesh_internal.h"
#include "autograsp/sim/trial_replay_internal.h"

namespace autograsp::sim {
namespace {

/// Appends `bytes` to buffer 0 (4-byte aligned) as a new buffer view; returns its index.
int AddBufferView(tinygltf::Model& g, const void* bytes, size_t size, int target) {
  std::vector<unsigned char>& buf = g.buffers[0].data;
  while (buf.size() % 4 != 0) buf.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buf.size();
  view.byteLength = size;
  if (target != 0) view.target = target;
  const auto* p = static_cast<const unsigned char*>(bytes);
  buf.insert(buf.end(), p, p + size);
  g.bufferViews.push_back(view);
  return static_cast<int>(g.bufferViews.size()) - 1;
}

/// A float accessor over `values` (`width` floats per element), with min and
/// max per component when `bounds` (glTF requires them for positions and
/// animation inputs).
int AddFloatAccessor(tinygltf::Model& g, const std::vector<float>& values, int width, int type,
                     int target, bool bounds) {
  tinygltf::Accessor a;
  a.bufferView = AddBufferView(g, values.data(), values.size() * sizeof(float), target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = values.size() / width;
  a.type = type;
  if (bounds && !values.empty()) {
    a.minValues.assign(width, std::numeric_limits<double>::infinity());
    a.maxValues.assign(width, -std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < values.size(); ++i) {
      const size_t k = i % width;
      a.minValues[k] = std::min(a.minValues[k], static_cast<double>(values[i]));
      a.maxValues[k] = std::max(a.maxValues[k], static_cast<double>(values[i]));
    }
  }
  g.accessors.push_back(a);
  return static_cast<int>(g.accessors.size()) - 1;
}

/// glTF quaternion order (x, y, z, w) from MuJoCo's (w, x, y, z).
std::vector<double> GltfQuat(const mjtNum* wxyz) { return {wxyz[1], wxyz[2], wxyz[3], wxyz[0]}; }

/// The geom's colour: its material's if it has one, else its own rgba.
std::array<float, 4> GeomRgba(const mjModel* m, int geom) {
  const float* c =
      m->geom_matid[geom] >= 0 ? m->mat_rgba + 4 * m->geom_matid[geom] : m->geom_rgba + 4 * geom;
  return {c[0], c[1], c[2], c[3]};
}

/// The material of colour `rgba`, one per colour.
int MaterialFor(tinygltf::Model& g, std::map<std::array<float, 4>, int>& by_rgba,
                const std::array<float, 4>& rgba) {
  auto it = by_rgba.find(rgba);
  if (it != by_rgba.end()) return it->second;
  tinygltf::Material mat;
  std::ostringstream name;
  name << "rgba(" << rgba[0] << "," << rgba[1] << "," << rgba[2] << "," << rgba[3] << ")";
  mat.name = name.str();
  mat.pbrMetallicRoughness.baseColorFactor = {rgba[0], rgba[1], rgba[2], rgba[3]};
  mat.pbrMetallicRoughness.metallicFactor = 0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.8;
  mat.doubleSided = true;  // planes and open meshes show from both sides
  if (rgba[3] < 1) mat.alphaMode = "BLEND";
  g.materials.push_back(mat);
  const int index = static_cast<int>(g.materials.size()) - 1;
  by_rgba.emplace(rgba, index);
  return index;
}

std::string BodyName(const mjModel* m, int body) {
  const char* n = mj_id2name(m, mjOBJ_BODY, body);
  return n && *n ? n : "body" + std::to_string(body);
}

}  // namespace

Result<ReplayGltfStats> TrialReplay::WriteGltf(const std::string& path) const {
  const mjModel* m = impl_->m;
  const ReplayFrames& fr = impl_->frames;
  if (fr.size() == 0) return InvalidInput(path + ": the replay has no frames");

  tinygltf::Model g;
  g.asset.version = "2.0";
  g.asset.generator = "autograsp TrialReplay";
  g.buffers.emplace_back();
  std::map<std::array<float, 4>, int> materials;
  ReplayGltfStats stats;

  // Root: MuJoCo's z-up world turned to glTF's y-up (-90 deg about x).
  tinygltf::Node root;
  root.name = "world";
  root.rotation = {-std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  g.nodes.push_back(root);

  // Every body's world pose per frame (bodies are flat under the root, so the
  // animation holds world poses and needs no tree arithmetic).
  mjData* d = mj_makeData(m);
  const int nb = m->nbody, nf = fr.size();
  std::vector<mjtNum> xpos(static_cast<size_t>(nf) * nb * 3),
      xquat(static_cast<size_t>(nf) * nb * 4);
  for (int f = 0; f < nf; ++f) {
    impl_->SetFrame(d, f);
    std::copy_n(d->xpos, 3 * nb, xpos.begin() + static_cast<size_t>(f) * nb * 3);
    std::copy_n(d->xquat, 4 * nb, xquat.begin() + static_cast<size_t>(f) * nb * 4);
  }
  mj_deleteData(d);

  std::vector<int> body_node(nb, -1);
  for (int b = 0; b < nb; ++b) {
    tinygltf::Node n;
    n.name = BodyName(m, b);
    n.translation = {xpos[3 * b], xpos[3 * b + 1], xpos[3 * b + 2]};
    n.rotation = GltfQuat(&xquat[4 * b]);
    g.nodes.push_back(n);
    body_node[b] = static_cast<int>(g.nodes.size()) - 1;
    g.nodes[0].children.push_back(body_node[b]);
  }

  for (int geom = 0; geom < m->ngeom; ++geom) {
    if (m->geom_group[geom] > 2) continue;  // MuJoCo's viewer hides groups 3-5 by default
    const std::array<float, 4> rgba = GeomRgba(m, geom);
    if (rgba[3] <= 0) continue;
    const TriangleSoup soup = GeomTriangles(m, geom);
    if (soup.positions.empty()) continue;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = AddFloatAccessor(g, soup.positions, 3, TINYGLTF_TYPE_VEC3,
                                                   TINYGLTF_TARGET_ARRAY_BUFFER, true);
    prim.attributes["NORMAL"] = AddFloatAccessor(g, soup.normals, 3, TINYGLTF_TYPE_VEC3,
                                                 TINYGLTF_TARGET_ARRAY_BUFFER, false);
    prim.material = MaterialFor(g, materials, rgba);
    tinygltf::Mesh mesh;
    const char* gname = mj_id2name(m, mjOBJ_GEOM, geom);
    mesh.name = gname && *gname ? gname : "geom" + std::to_string(geom);
    mesh.primitives.push_back(prim);
    g.meshes.push_back(mesh);
    tinygltf::Node n;
    n.name = mesh.name;
    n.mesh = static_cast<int>(g.meshes.size()) - 1;
    n.translation = {m->geom_pos[3 * geom], m->geom_pos[3 * geom + 1], m->geom_pos[3 * geom + 2]};
    n.rotation = GltfQuat(m->geom_quat + 4 * geom);
    g.nodes.push_back(n);
    g.nodes[body_node[m->geom_bodyid[geom]]].children.push_back(static_cast<int>(g.nodes.size()) -
                                                                1);
    ++stats.meshes;
  }

  // The animation: keys at the sample times from frame 0, for the bodies that move.
  std::vector<float> times(nf);
  for (int f = 0; f < nf; ++f) times[f] = static_cast<float>(fr.time_s[f] - fr.time_s[0]);
  tinygltf::Animation anim;
  anim.name = "trial";
  int time_accessor = -1;
  for (int b = 1; b < nb && nf > 1; ++b) {
    bool moves = false;
    for (int f = 1; f < nf && !moves; ++f) {
      const size_t i = static_cast<size_t>(f) * nb + b;
      for (int k = 0; k < 3; ++k) moves |= std::abs(xpos[3 * i + k] - xpos[3 * b + k]) > 1e-6;
      for (int k = 0; k < 4; ++k) moves |= std::abs(xquat[4 * i + k] - xquat[4 * b + k]) > 1e-6;
    }
    if (!moves) continue;
    if (time_accessor < 0) {
      time_accessor = AddFloatAccessor(g, times, 1, TINYGLTF_TYPE_SCALAR, 0, true);
    }
    std::vector<float> tr, rot;
    tr.reserve(3 * nf);
    rot.reserve(4 * nf);
    std::array<double, 4> prev{0, 0, 0, 1};
    for (int f = 0; f < nf; ++f) {
      const size_t i = static_cast<size_t>(f) * nb + b;
      for (int k = 0; k < 3; ++k) tr.push_back(static_cast<float>(xpos[3 * i + k]));
      const std::vector<double> q = GltfQuat(&xquat[4 * i]);
      // q and -q are one rotation: keep neighbours in one hemisphere so that
      // the viewer's interpolation takes the short way.
      double dot = 0;
      for (int k = 0; k < 4; ++k) dot += q[k] * prev[k];
      const double s = (f > 0 && dot < 0) ? -1 : 1;
      for (int k = 0; k < 4; ++k) {
        prev[k] = s * q[k];
        rot.push_back(static_cast<float>(prev[k]));
      }
    }
    for (const auto& [values, width, type, prop] :
         {std::tuple{&tr, 3, TINYGLTF_TYPE_VEC3, "translation"},
          std::tuple{&rot, 4, TINYGLTF_TYPE_VEC4, "rotation"}}) {
      tinygltf::AnimationSampler sampler;
      sampler.input = time_accessor;
      sampler.output = AddFloatAccessor(g, *values, width, type, 0, false);
      sampler.interpolation = "LINEAR";
      anim.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
      channel.target_node = body_node[b];
      channel.target_path = prop;
      anim.channels.push_back(channel);
    }
    ++stats.animated;
  }
  if (!anim.channels.empty()) g.animations.push_back(anim);

  tinygltf::Scene scene;
  scene.name = "trial";
  scene.nodes = {0};
  g.scenes.push_back(scene);
  g.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&g, out, /*prettyPrint=*/false, /*writeBinary=*/true)) {
    return Internal(path + ": tinygltf could not serialize the scene");
  }
  const std::string bytes = out.str();
  AG_RETURN_IF_ERROR(WriteFileAtomic(path, bytes));
  stats.nodes = static_cast<int>(g.nodes.size());
  stats.keyframes = nf;
  stats.bytes = bytes.size();
  return stats;
}

}  // namespace autograsp::sim
