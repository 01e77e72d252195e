#pragma once
/// The float, structure-of-arrays form of a CollisionChecker's model and
/// obstacles that the batch kernels read (batch_kernel_internal.h). No Eigen
/// here: the AVX2 kernel's translation unit must not instantiate Eigen's (or
/// any shared) inline code for its own target.
#include <cstdint>
#include <vector>

namespace autograsp::collision {

/// Obstacle kinds, in ShapeKind's order (collision_checker.cc checks it).
enum PackedKind : int {
  kPackedBox = 0,
  kPackedCylinder = 1,
  kPackedSphere = 2,
  kPackedCapsule = 3
};

struct PackedObstacle {
  int kind = 0;        ///< a PackedKind
  float R_OB[9] = {};  ///< rotation from B to O, row-major (p_O = R_OB (p_B - c))
  float c_B[3] = {};   ///< centre in B, m
  float half[3] = {};  ///< box: half sides; cylinder: radius, half height; capsule: radius,
                       ///< half length; sphere: radius
  float bound_m = 0;   ///< bounding radius about the centre, m
};

struct PackedScene {
  int dof = 0;
  std::vector<float> X_prev;   ///< per joint 12: rotation row-major then translation
  std::vector<float> axis;     ///< per joint 3
  std::vector<float> ref;      ///< per joint
  std::vector<uint8_t> slide;  ///< per joint: 1 slide, 0 hinge
  /// Spheres of link k are [sphere_begin[k], sphere_begin[k+1]); link-frame
  /// coordinates (link 0's are in B).
  std::vector<int> sphere_begin;
  std::vector<float> sx, sy, sz, sr;
  std::vector<float> bx, by, bz, br;  ///< per link: bounding sphere, link frame
  /// Groups of link k are [group_begin[k], group_begin[k+1]); group g holds
  /// spheres [group_sphere[g], group_sphere[g+1]) and its bound (link frame).
  std::vector<int> group_begin, group_sphere;
  std::vector<float> gx, gy, gz, gr;
  /// Tested against links 1..dof only: the root link meets none of them
  /// (CollisionChecker leaves out the ones it meets).
  std::vector<PackedObstacle> obstacles;
  /// Per link b: the links a < b it is tested against.
  std::vector<std::vector<int>> partners;
};

/// The two compilations of the kernel (batch_kernel_avx2.cc, batch_kernel_baseline.cc).
void BatchKernelAvx2(const PackedScene& scene, const double* q, int n, uint8_t* out);
void BatchKernelBaseline(const PackedScene& scene, const double* q, int n, uint8_t* out);

}  // namespace autograsp::collision
