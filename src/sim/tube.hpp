#pragma once
// Internal: rough-walled tunnels as tessellated tubes around a horizontal centerline, and the
// carving that opens a fork where two tubes meet.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "sightline/sim/mesh.hpp"

namespace sightline::sim::detail {

struct TubeStation {
  Eigen::Vector3d center;   // on the floor, at the tube's mid-width
  Eigen::Vector3d tangent;  // horizontal unit
  Eigen::Vector3d lateral;  // z x tangent (to the left)
  double s = 0.0;           // arc length [m]
  double width_m = 3.5;
  double height_m = 2.8;
};

struct TubeShape {
  double station_spacing_m = 0.3;
  int ring_vertices = 40;
  double squareness = 4.0;         // superellipse exponent: 2 is an ellipse, large is a box
  double wall_roughness_m = 0.1;   // amplitude of the coarse wall relief
  double roughness_scale_m = 0.9;  // size of the coarse relief
  double floor_roughness_m = 0.01;
  double floor_undulation_m = 0.0;  // slow rise and fall of the floor (caves)
  bool cap_start = true;
  bool cap_end = true;
  std::uint64_t seed = 0;
};

// Stations of a centerline that starts at `start` heading `heading_rad` and bends with a
// seeded, smoothly varying curvature of at most `max_curvature` [1/m].
std::vector<TubeStation> curved_centerline(const Eigen::Vector3d& start, double heading_rad,
                                           double length_m, double max_curvature,
                                           const std::function<double(double)>& width_m,
                                           const std::function<double(double)>& height_m,
                                           const TubeShape& shape);

// Appends the tube's wall, floor, roof and end caps to `mesh`.
void tessellate_tube(const std::vector<TubeStation>& stations, const TubeShape& shape,
                     std::uint16_t material, Mesh& mesh);

// True if p lies well inside the tube's free space (above its floor, inside its walls, between
// its end stations).
bool inside_tube(const std::vector<TubeStation>& stations, const Eigen::Vector3f& p, double shrink);

// Removes the triangles of `mesh` from index `first` to `last` that lie inside `other`.
void carve(Mesh& mesh, std::size_t first, std::size_t last, const std::vector<TubeStation>& other);

// Floor height of the tube at arc length s and lateral offset u (before roughness).
double floor_height(const TubeShape& shape, double s, double u);

}  // namespace sightline::sim::detail
