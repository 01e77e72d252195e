// The reachability map's file (little-endian throughout):
//
//   "AGREACH\n"                      8 bytes, the format
//   u32 version                      1
//   str robot, str chain, str tip    (str: u32 length, then the bytes)
//   u32 joints, then str per joint
//   f64 cell_m, u32 num_directions, f64 joint_step_deg, u32 sampled_joints,
//   u32 elbow_joint, u32 wrist_joint, f64 half_extent_m,
//   u32 well_min_directions, u32 less_well_min_directions
//   f64 X_R_S translation (3), f64 X_R_S rotation (9, row-major)
//   u64 fingerprint, i64 samples
//   u32 nx, ny, nz, f64 origin_S (3)
//   u32 non-empty cells, then per cell: u32 index, 8 x u64 direction bits
//   u64 FNV-1a of every byte before it
//
// The directions themselves are not stored: they are the Saff-Kuijlaars
// spiral of num_directions points, recomputed on load.
#include <cstring>
#include <fstream>
#include <sstream>

#include "autograsp/common/files.h"
#include "autograsp/planning/fnv1a_internal.h"
#include "autograsp/planning/reachability_map.h"
#include "autograsp/planning/sphere_directions.h"

namespace autograsp::planning {
namespace {

constexpr char kMagic[8] = {'A', 'G', 'R', 'E', 'A', 'C', 'H', '\n'};
constexpr uint32_t kVersion = 1;

uint64_t Fnv1a(const char* p, size_t n) {
  internal::Fnv1a64 h;
  h.Add(p, n);
  return h.value();
}

class Writer {
 public:
  template <typename T>
  void Put(T v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void Str(const std::string& s) {
    Put(static_cast<uint32_t>(s.size()));
    out_ += s;
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, size_t end) : in_(bytes), end_(end) {}
  template <typename T>
  bool Get(T* v) {
    if (pos_ + sizeof(T) > end_) return false;
    std::memcpy(v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  bool Str(std::string* s) {
    uint32_t n;
    if (!Get(&n) || n > 4096 || pos_ + n > end_) return false;
    s->assign(in_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  size_t pos() const { return pos_; }

 private:
  const std::string& in_;
  size_t end_;
  size_t pos_ = 0;
};

}  // namespace

Status SaveReachabilityMap(const ReachabilityMap& map, const std::string& path) {
  const ReachabilityMapOptions& o = map.options;
  const ReachGrid& g = map.grid;
  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.Put(kVersion);
  w.Str(map.robot);
  w.Str(map.chain);
  w.Str(map.tip_frame);
  w.Put(static_cast<uint32_t>(map.joint_names.size()));
  for (const std::string& j : map.joint_names) w.Str(j);
  w.Put(o.cell_m);
  w.Put(static_cast<uint32_t>(o.num_directions));
  w.Put(o.joint_step_deg);
  w.Put(static_cast<uint32_t>(o.sampled_joints));
  w.Put(static_cast<uint32_t>(o.elbow_joint));
  w.Put(static_cast<uint32_t>(o.wrist_joint));
  w.Put(o.half_extent_m);
  w.Put(static_cast<uint32_t>(o.well_min_directions));
  w.Put(static_cast<uint32_t>(o.less_well_min_directions));
  for (int a = 0; a < 3; ++a) w.Put(map.X_R_S.translation()[a]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w.Put(map.X_R_S.linear()(r, c));
  w.Put(map.fingerprint);
  w.Put(map.samples);
  w.Put(static_cast<uint32_t>(g.nx));
  w.Put(static_cast<uint32_t>(g.ny));
  w.Put(static_cast<uint32_t>(g.nz));
  for (int a = 0; a < 3; ++a) w.Put(g.origin_S[a]);
  w.Put(static_cast<uint32_t>(map.reachable_cells()));
  for (size_t c = 0; c < g.cells.size(); ++c) {
    if (g.cells[c].empty()) continue;
    w.Put(static_cast<uint32_t>(c));
    for (uint64_t word : g.cells[c].bits) w.Put(word);
  }
  w.Put(Fnv1a(w.bytes().data(), w.bytes().size()));
  return WriteFileAtomic(path, w.bytes());
}

Result<ReachabilityMap> LoadReachabilityMap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound(path + ": cannot open the reachability map");
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string bytes = buf.str();
  const std::string where = path + ": ";
  if (bytes.size() < sizeof kMagic + 4 + 8 || std::memcmp(bytes.data(), kMagic, 8) != 0)
    return InvalidInput(where + "not a reachability map (no AGREACH header)");
  uint32_t version;
  std::memcpy(&version, bytes.data() + 8, 4);
  if (version != kVersion)
    return InvalidInput(where + "reachability map format version " + std::to_string(version) +
                        ", this build reads version " + std::to_string(kVersion) +
                        ": rebuild it with `autograsp reach build`");
  const size_t body = bytes.size() - 8;
  uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (stored != Fnv1a(bytes.data(), body))
    return InvalidInput(where + "checksum mismatch: the file is truncated or corrupted");

  Reader r(bytes, body);
  char magic[8];
  for (char& m : magic) r.Get(&m);
  r.Get(&version);
  ReachabilityMap map;
  ReachabilityMapOptions& o = map.options;
  ReachGrid& g = map.grid;
  uint32_t joints, u[8], dims[3], cells;
  bool ok = r.Str(&map.robot) && r.Str(&map.chain) && r.Str(&map.tip_frame) && r.Get(&joints) &&
            joints <= 64;
  for (uint32_t j = 0; ok && j < joints; ++j) ok = r.Str(&map.joint_names.emplace_back());
  ok = ok && r.Get(&o.cell_m) && r.Get(&u[0]) && r.Get(&o.joint_step_deg) && r.Get(&u[1]) &&
       r.Get(&u[2]) && r.Get(&u[3]) && r.Get(&o.half_extent_m) && r.Get(&u[4]) && r.Get(&u[5]);
  Vec3 t;
  Mat3 R;
  for (int a = 0; ok && a < 3; ++a) ok = r.Get(&t[a]);
  for (int k = 0; ok && k < 9; ++k) ok = r.Get(&R(k / 3, k % 3));
  ok = ok && r.Get(&map.fingerprint) && r.Get(&map.samples) && r.Get(&dims[0]) && r.Get(&dims[1]) &&
       r.Get(&dims[2]);
  for (int a = 0; ok && a < 3; ++a) ok = r.Get(&g.origin_S[a]);
  ok = ok && r.Get(&cells);
  if (!ok) return InvalidInput(where + "header ends early or has an over-long field");
  o.num_directions = static_cast<int>(u[0]);
  o.sampled_joints = static_cast<int>(u[1]);
  o.elbow_joint = static_cast<int>(u[2]);
  o.wrist_joint = static_cast<int>(u[3]);
  o.well_min_directions = static_cast<int>(u[4]);
  o.less_well_min_directions = static_cast<int>(u[5]);
  if (Status s = o.Check(); !s.ok()) return InvalidInput(where + s.message());
  if (!t.allFinite() || !R.allFinite() || !((R * R.transpose() - Mat3::Identity()).norm() < 1e-6))
    return InvalidInput(where + "X_R_S is not a rigid transform");
  if (!g.origin_S.allFinite()) return InvalidInput(where + "origin_S is not finite");
  for (uint32_t d : dims)
    if (d == 0 || d > 1024) return InvalidInput(where + "grid dimensions must be in [1, 1024]");
  map.X_R_S.translation() = t;
  map.X_R_S.linear() = R;
  g.nx = static_cast<int>(dims[0]);
  g.ny = static_cast<int>(dims[1]);
  g.nz = static_cast<int>(dims[2]);
  g.cell_m = o.cell_m;
  if (static_cast<int64_t>(g.nx) * g.ny * g.nz > (int64_t{1} << 27))
    return InvalidInput(where + "grid has too many cells");
  if (cells > static_cast<uint32_t>(g.num_cells()))
    return InvalidInput(where + "more stored cells than the grid has");
  g.cells.assign(static_cast<size_t>(g.num_cells()), DirectionSet{});
  const uint64_t high_mask =
      o.num_directions % 64 == 0 ? ~uint64_t{0} : (uint64_t{1} << (o.num_directions % 64)) - 1;
  for (uint32_t c = 0; c < cells; ++c) {
    uint32_t index;
    DirectionSet set;
    if (!r.Get(&index)) return InvalidInput(where + "cell list ends early");
    for (uint64_t& word : set.bits)
      if (!r.Get(&word)) return InvalidInput(where + "cell list ends early");
    if (index >= static_cast<uint32_t>(g.num_cells()))
      return InvalidInput(where + "cell index " + std::to_string(index) + " is outside the grid");
    // No bits at or beyond num_directions.
    for (int w = 0; w < DirectionSet::kMaxDirections / 64; ++w) {
      const int first = w * 64;
      const uint64_t allowed = first + 64 <= o.num_directions ? ~uint64_t{0}
                               : first < o.num_directions     ? high_mask
                                                              : 0;
      if (set.bits[w] & ~allowed)
        return InvalidInput(where + "cell " + std::to_string(index) +
                            " has directions beyond num_directions");
    }
    g.cells[index] = set;
  }
  if (r.pos() != body) return InvalidInput(where + "bytes after the cell list");
  g.directions_S = SaffKuijlaarsSpiral(o.num_directions);
  map.ClassifyCells();
  return map;
}

Status CheckReachabilityMapFor(const ReachabilityMap& map, const robot::ArmKinematics& arm,
                               const std::string& path) {
  const std::string rebuild =
      ": rebuild it with `autograsp reach build --robot " + map.robot + " --out " + path + "`";
  if (map.joint_names != arm.joint_names() || map.tip_frame != arm.tip_name())
    return InvalidInput(path + ": built for robot " + map.robot + " chain '" + map.chain +
                        "' (tip " + map.tip_frame + "), whose joints differ from this arm's" +
                        rebuild);
  if (map.fingerprint != KinematicsFingerprint(arm))
    return InvalidInput(path + ": built for robot " + map.robot + " chain '" + map.chain +
                        "' with other kinematics (link offsets, axes or limits changed since)" +
                        rebuild);
  return Status::Ok();
}

Result<ReachabilityMap> LoadReachabilityMapFor(const std::string& path,
                                               const robot::ArmKinematics& arm) {
  auto map = LoadReachabilityMap(path);
  if (!map.ok()) return map.status();
  if (Status s = CheckReachabilityMapFor(*map, arm, path); !s.ok()) return s;
  return map;
}

}  // namespace autograsp::planning
