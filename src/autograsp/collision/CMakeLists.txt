# Collision model and checking (docs/collision.md). FCL (Debian libfcl-dev) is
# the reference the sphere model is tested and benchmarked against; only
# fcl_reference.cc includes it.
find_package(fcl REQUIRED)
autograsp_module(NAME collision DEPS autograsp::robot PRIVATE_DEPS fcl)
# The batch kernel is compiled twice, for AVX2 + FMA (by a target pragma in
# batch_kernel_avx2.cc, not a file-wide -mavx2) and for the x86-64 baseline;
# CollisionChecker picks one at run time from the CPU's features.
