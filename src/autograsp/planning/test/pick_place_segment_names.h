#pragma once
// The segments of a pick-and-place path, in paper 002's task order, as the
// planning tests name them (planning accepts any non-empty name).
namespace sn {
inline constexpr const char* kApproach = "approach";
inline constexpr const char* kGrasp = "grasp";
inline constexpr const char* kLift = "lift";
inline constexpr const char* kCarryOver = "carry_over";
inline constexpr const char* kPlace = "place";
inline constexpr const char* kRelease = "release";
inline constexpr const char* kRetreat = "retreat";
}  // namespace sn
