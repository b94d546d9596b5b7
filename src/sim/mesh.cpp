#include "sightline/sim/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sightline/sim/rng.hpp"

namespace sightline::sim {

using Eigen::Vector3f;

void Mesh::add_triangle(const Vector3f& a, const Vector3f& b, const Vector3f& c,
                        std::uint16_t material, std::int32_t object) {
  // Degenerate slivers (from tessellating poles or flattened floors) can never be hit.
  if ((b - a).cross(c - a).squaredNorm() < 1e-14F) return;
  triangles_.push_back(Triangle{a, b, c, material, object});
}

void Mesh::add_quad(const Vector3f& a, const Vector3f& b, const Vector3f& c, const Vector3f& d,
                    std::uint16_t material, std::int32_t object) {
  add_triangle(a, b, c, material, object);
  add_triangle(a, c, d, material, object);
}

void add_box(Mesh& mesh, const Eigen::Isometry3f& pose, const Vector3f& size, Tag tag) {
  const Vector3f h = size / 2.0F;
  auto corner = [&](int i) {
    return Vector3f(pose * Vector3f((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                    (i & 4) ? h.z() : -h.z()));
  };
  static constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : kFaces) {
    mesh.add_quad(corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3]), tag.material, tag.object);
  }
}

void add_cylinder(Mesh& mesh, const Eigen::Isometry3f& pose, float radius, float height,
                  int segments, Tag tag) {
  const Vector3f bottom_center = pose * Vector3f(0, 0, 0);
  const Vector3f top_center = pose * Vector3f(0, 0, height);
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0F * std::numbers::pi_v<float> * static_cast<float>(i) / segments;
    const float a1 = 2.0F * std::numbers::pi_v<float> * static_cast<float>(i + 1) / segments;
    const Vector3f b0 = pose * Vector3f(radius * std::cos(a0), radius * std::sin(a0), 0);
    const Vector3f b1 = pose * Vector3f(radius * std::cos(a1), radius * std::sin(a1), 0);
    const Vector3f t0 = pose * Vector3f(radius * std::cos(a0), radius * std::sin(a0), height);
    const Vector3f t1 = pose * Vector3f(radius * std::cos(a1), radius * std::sin(a1), height);
    mesh.add_quad(b0, b1, t1, t0, tag.material, tag.object);
    mesh.add_triangle(bottom_center, b1, b0, tag.material, tag.object);
    mesh.add_triangle(top_center, t0, t1, tag.material, tag.object);
  }
}

void add_ellipsoid(Mesh& mesh, const Eigen::Isometry3f& pose, const Vector3f& radii, int rings,
                   int segments, float bumpiness, std::uint64_t seed, Tag tag,
                   bool upper_half_only) {
  const float pi = std::numbers::pi_v<float>;
  const float lowest = upper_half_only ? 0.0F : -pi / 2.0F;
  auto vertex = [&](int ring, int seg) {
    const float lat = lowest + (pi / 2.0F - lowest) * static_cast<float>(ring) / rings;
    const float lon = 2.0F * pi * static_cast<float>(seg % segments) / segments;
    const Vector3f unit(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                        std::sin(lat));
    float scale = 1.0F;
    if (bumpiness > 0.0F) {
      const double n = value_noise(seed, 2.0 * unit.x() + 11.0, 2.0 * unit.y(), 2.0 * unit.z());
      scale += bumpiness * static_cast<float>(n);
    }
    return Vector3f(pose * Vector3f(unit.cwiseProduct(radii) * scale));
  };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      mesh.add_quad(vertex(r, s), vertex(r, s + 1), vertex(r + 1, s + 1), vertex(r + 1, s),
                    tag.material, tag.object);
    }
  }
  if (upper_half_only) {  // flat base disc
    const Vector3f center = pose * Vector3f(0, 0, 0);
    for (int s = 0; s < segments; ++s) {
      mesh.add_triangle(center, vertex(0, s + 1), vertex(0, s), tag.material, tag.object);
    }
  }
}

void add_torus(Mesh& mesh, const Eigen::Isometry3f& pose, float major_radius, float minor_radius,
               int segments, int sides, Tag tag) {
  const float pi = std::numbers::pi_v<float>;
  auto vertex = [&](int seg, int side) {
    const float u = 2.0F * pi * static_cast<float>(seg % segments) / segments;
    const float v = 2.0F * pi * static_cast<float>(side % sides) / sides;
    const float ring = major_radius + minor_radius * std::cos(v);
    return Vector3f(pose * Vector3f(ring * std::cos(u), ring * std::sin(u),
                                    minor_radius * (1.0F + std::sin(v))));
  };
  for (int s = 0; s < segments; ++s) {
    for (int k = 0; k < sides; ++k) {
      mesh.add_quad(vertex(s, k), vertex(s + 1, k), vertex(s + 1, k + 1), vertex(s, k + 1),
                    tag.material, tag.object);
    }
  }
}

void object_bounds(const Mesh& mesh, std::int32_t object, const Eigen::Isometry3f& world_to_local,
                   Vector3f& lo, Vector3f& hi) {
  lo = Vector3f::Constant(std::numeric_limits<float>::max());
  hi = Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (const Triangle& t : mesh.triangles()) {
    if (t.object != object) continue;
    for (const Vector3f* v : {&t.a, &t.b, &t.c}) {
      const Vector3f p = world_to_local * *v;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
}

float point_triangle_distance(const Vector3f& p, const Triangle& t) {
  // Real-Time Collision Detection (Ericson) 5.1.5: closest point by Voronoi region.
  const Vector3f& a = t.a;
  const Vector3f& b = t.b;
  const Vector3f& c = t.c;
  const Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const float denom = 1.0F / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

}  // namespace sightline::sim
