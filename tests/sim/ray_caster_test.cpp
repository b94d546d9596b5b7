// The BVH ray caster against analytic answers and against brute force over every triangle.
#include "sightline/sim/ray_caster.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "sightline/sim/mesh.hpp"
#include "sightline/sim/rng.hpp"

namespace sightline::sim {
namespace {

using Eigen::Vector3f;

// Nearest hit by testing every triangle (Moller-Trumbore in double).
float brute_force(const std::vector<Triangle>& tris, const Vector3f& o, const Vector3f& d) {
  float best = std::numeric_limits<float>::infinity();
  for (const Triangle& t : tris) {
    const Eigen::Vector3d e1 = (t.b - t.a).cast<double>(), e2 = (t.c - t.a).cast<double>();
    const Eigen::Vector3d p = d.cast<double>().cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = (o - t.a).cast<double>();
    const double u = s.dot(p) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.cast<double>().dot(q) / det;
    const double dist = e2.dot(q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && dist > 0 && dist < best) best = static_cast<float>(dist);
  }
  return best;
}

TEST(RayCaster, HitsTheNearFaceOfABoxAtTheAnalyticDistance) {
  Mesh mesh;
  add_box(mesh, Eigen::Isometry3f(Eigen::Translation3f(5.0F, 0.0F, 0.0F)), {1.0F, 2.0F, 2.0F},
          Tag{3, 7});
  const RayCaster caster(mesh.triangles());
  RayHit hit;
  ASSERT_TRUE(caster.cast({0, 0.3F, 0.2F}, {1, 0, 0}, 0.0F, 100.0F, hit));
  EXPECT_NEAR(hit.distance_m, 4.5F, 1e-5F);
  EXPECT_NEAR(hit.normal.x(), -1.0F, 1e-6F);
  EXPECT_EQ(caster.triangles()[hit.triangle].material, 3);
  EXPECT_EQ(caster.triangles()[hit.triangle].object, 7);
  // Range limits: a max below the box misses, and the min skips the near face.
  EXPECT_FALSE(caster.cast({0, 0.3F, 0.2F}, {1, 0, 0}, 0.0F, 4.4F, hit));
  ASSERT_TRUE(caster.cast({0, 0.3F, 0.2F}, {1, 0, 0}, 4.6F, 100.0F, hit));
  EXPECT_NEAR(hit.distance_m, 5.5F, 1e-5F);
  EXPECT_FALSE(caster.cast({0, 0.3F, 0.2F}, {-1, 0, 0}, 0.0F, 100.0F, hit));
  EXPECT_FALSE(caster.cast({0, 1.1F, 0.0F}, {1, 0, 0}, 0.0F, 100.0F, hit));  // passes beside
}

TEST(RayCaster, MatchesBruteForceOnAClutteredScene) {
  // 400 rays keep the test fast under AddressSanitizer; the seed fixes them.
  Mesh mesh;
  Rng rng(42);
  for (int i = 0; i < 60; ++i) {
    Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
    pose.rotate(Eigen::AngleAxisf(static_cast<float>(rng.uniform(0, 6.28)),
                                  Vector3f(0.3F, 0.2F, 1.0F).normalized()));
    pose.pretranslate(Vector3f(static_cast<float>(rng.uniform(-10, 10)),
                               static_cast<float>(rng.uniform(-10, 10)),
                               static_cast<float>(rng.uniform(-2, 2))));
    if (i % 3 == 0) {
      add_box(mesh, pose, Vector3f::Constant(static_cast<float>(rng.uniform(0.2, 2.0))), Tag{});
    } else if (i % 3 == 1) {
      add_cylinder(mesh, pose, 0.4F, 1.5F, 12, Tag{});
    } else {
      add_ellipsoid(mesh, pose, {0.5F, 0.7F, 0.4F}, 6, 10, 0.2F, 9, Tag{});
    }
  }
  const RayCaster caster(mesh.triangles());
  int hits = 0;
  for (int i = 0; i < 400; ++i) {
    const Vector3f o(static_cast<float>(rng.uniform(-3, 3)), static_cast<float>(rng.uniform(-3, 3)),
                     0.0F);
    const Vector3f d = Vector3f(static_cast<float>(rng.normal()), static_cast<float>(rng.normal()),
                                static_cast<float>(0.3 * rng.normal()))
                           .normalized();
    const float expected = brute_force(mesh.triangles(), o, d);
    RayHit hit;
    const bool found = caster.cast(o, d, 0.0F, 1000.0F, hit);
    ASSERT_EQ(found, std::isfinite(expected)) << "ray " << i;
    if (found) {
      ++hits;
      EXPECT_NEAR(hit.distance_m, expected, 1e-4F) << "ray " << i;
    }
  }
  EXPECT_GT(hits, 60);  // the comparison covered many real hits
}

TEST(PointTriangleDistance, CoversFaceEdgeAndVertexRegions) {
  const Triangle t{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, -1};
  EXPECT_NEAR(point_triangle_distance({0.2F, 0.2F, 0.5F}, t), 0.5F, 1e-6F);             // face
  EXPECT_NEAR(point_triangle_distance({0.5F, -1.0F, 0.0F}, t), 1.0F, 1e-6F);            // edge ab
  EXPECT_NEAR(point_triangle_distance({-3.0F, -4.0F, 0.0F}, t), 5.0F, 1e-6F);           // vertex a
  EXPECT_NEAR(point_triangle_distance({1.0F, 1.0F, 0.0F}, t), std::sqrt(0.5F), 1e-6F);  // bc
}

}  // namespace
}  // namespace sightline::sim
