#pragma once
/// Convex hulls of 2D points (image or table-plane coordinates).
#include <Eigen/Core>
#include <vector>

namespace autograsp {

/// Convex hull by Andrew's monotone chain, counter-clockwise (in a frame
/// whose second axis is 90 deg counter-clockwise from its first), without
/// collinear points; fewer than 3 points come back sorted.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);

/// Whether q is inside or on the counter-clockwise convex polygon `hull`
/// (false for fewer than 3 vertices).
bool InsideConvexPolygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q);

}  // namespace autograsp
