#include "tube.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sightline/sim/rng.hpp"

namespace sightline::sim::detail {

using Eigen::Vector3d;
using Eigen::Vector3f;

std::vector<TubeStation> curved_centerline(const Vector3d& start, double heading_rad,
                                           double length_m, double max_curvature,
                                           const std::function<double(double)>& width_m,
                                           const std::function<double(double)>& height_m,
                                           const TubeShape& shape) {
  std::vector<TubeStation> stations;
  const int count =
      std::max(2, static_cast<int>(std::ceil(length_m / shape.station_spacing_m)) + 1);
  Vector3d p = start;
  double heading = heading_rad;
  for (int i = 0; i < count; ++i) {
    const double s = i * shape.station_spacing_m;
    TubeStation st;
    st.center = p;
    st.tangent = Vector3d(std::cos(heading), std::sin(heading), 0.0);
    st.lateral = Vector3d(-std::sin(heading), std::cos(heading), 0.0);
    st.s = s;
    st.width_m = width_m(s);
    st.height_m = height_m(s);
    stations.push_back(st);
    // Curvature varies over ~12 m, so bends are smooth and a robot can follow them.
    const double kappa = max_curvature * value_noise(shape.seed ^ 0xC0FFEEULL, s / 12.0, 0.5, 0.5);
    heading += kappa * shape.station_spacing_m;
    p += shape.station_spacing_m * st.tangent;
  }
  return stations;
}

double floor_height(const TubeShape& shape, double s, double u) {
  return shape.floor_undulation_m * value_noise(shape.seed ^ 0xF100ULL, s / 6.0, u / 6.0, 0.5) +
         shape.floor_roughness_m * value_noise(shape.seed ^ 0xF200ULL, s / 0.4, u / 0.4, 0.5);
}

namespace {

// Cross-section point at ring angle theta (0 = left wall middle, counter-clockwise seen along
// the tangent), before the world transform: lateral u and height v.
Eigen::Vector2d section_point(const TubeStation& st, const TubeShape& shape, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double e = 2.0 / shape.squareness;
  const double u = 0.5 * st.width_m * std::copysign(std::pow(std::abs(c), e), c);
  double v = 0.5 * st.height_m * (1.0 + std::copysign(std::pow(std::abs(s), e), s));
  // Bottom third of the ring is the floor: flattened, only slightly rough.
  if (s < -0.5) return {u, floor_height(shape, st.s, u)};
  const double relief =
      shape.wall_roughness_m *
      (value_noise(shape.seed, st.s / shape.roughness_scale_m, theta * 2.0, 0.0) +
       0.4 * value_noise(shape.seed ^ 0xABCULL, st.s / (0.35 * shape.roughness_scale_m),
                         theta * 6.0, 0.0));
  const Eigen::Vector2d centre(0.0, 0.5 * st.height_m);
  Eigen::Vector2d q(u, v);
  const Eigen::Vector2d out = (q - centre).normalized();
  q += relief * out;
  // Keep walls above the floor line so the floor stays the lowest surface.
  q.y() = std::max(q.y(), floor_height(shape, st.s, q.x()) + 0.02);
  return q;
}

}  // namespace

void tessellate_tube(const std::vector<TubeStation>& stations, const TubeShape& shape,
                     std::uint16_t material, Mesh& mesh) {
  const int n = shape.ring_vertices;
  std::vector<Vector3f> ring_prev, ring;
  auto make_ring = [&](const TubeStation& st, std::vector<Vector3f>& out) {
    out.resize(n);
    for (int k = 0; k < n; ++k) {
      const double theta = 2.0 * std::numbers::pi * k / n;
      const Eigen::Vector2d q = section_point(st, shape, theta);
      out[k] = (st.center + q.x() * st.lateral + q.y() * Vector3d::UnitZ()).cast<float>();
    }
  };
  auto cap = [&](const TubeStation& st, const std::vector<Vector3f>& r) {
    const Vector3f c = (st.center + 0.5 * st.height_m * Vector3d::UnitZ()).cast<float>();
    for (int k = 0; k < n; ++k) mesh.add_triangle(c, r[k], r[(k + 1) % n], material, -1);
  };
  for (std::size_t i = 0; i < stations.size(); ++i) {
    make_ring(stations[i], ring);
    if (i == 0 && shape.cap_start) cap(stations[i], ring);
    if (i > 0) {
      for (int k = 0; k < n; ++k) {
        const int k1 = (k + 1) % n;
        mesh.add_quad(ring_prev[k], ring_prev[k1], ring[k1], ring[k], material, -1);
      }
    }
    std::swap(ring_prev, ring);
  }
  if (shape.cap_end) cap(stations.back(), ring_prev);
}

bool inside_tube(const std::vector<TubeStation>& stations, const Vector3f& pf, double shrink) {
  const Vector3d p = pf.cast<double>();
  double best = std::numeric_limits<double>::max();
  std::size_t best_i = 0;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const double d = (stations[i].center - p).head<2>().squaredNorm();
    if (d < best) {
      best = d;
      best_i = i;
    }
  }
  const TubeStation& st = stations[best_i];
  const Vector3d d = p - st.center;
  const double along = d.dot(st.tangent);
  if (best_i == 0 && along < 0.0) return false;
  if (best_i + 1 == stations.size() && along > 0.0) return false;
  const double u = d.dot(st.lateral);
  const double v = d.z();
  if (v < 0.25) return false;  // floors of both tubes stay
  const double a = std::abs(2.0 * u / st.width_m),
               b = std::abs(2.0 * (v - 0.5 * st.height_m) / st.height_m);
  return std::pow(a, 4.0) + std::pow(b, 4.0) < std::pow(shrink, 4.0);
}

void carve(Mesh& mesh, std::size_t first, std::size_t last, const std::vector<TubeStation>& other) {
  auto& tris = mesh.triangles();
  std::vector<Triangle> kept;
  kept.reserve(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (i >= first && i < last) {
      const Triangle& t = tris[i];
      const Vector3f c = (t.a + t.b + t.c) / 3.0F;
      if (inside_tube(other, c, 0.92)) continue;
    }
    kept.push_back(tris[i]);
  }
  tris = std::move(kept);
}

}  // namespace sightline::sim::detail
