// Scene generators: seeded, reproducible, holding the SubT artifacts at their sizes on the floor.
#include "sightline/sim/scene.hpp"

#include <gtest/gtest.h>

#include <set>

#include "sightline/sim/artifacts.hpp"
#include "sightline/sim/ray_caster.hpp"

namespace sightline::sim {
namespace {

class SceneKinds : public ::testing::TestWithParam<SceneKind> {};

TEST_P(SceneKinds, HoldsSixToTwelveArtifactsOfEveryClassRestingOnTheFloor) {
  const Scene scene = generate_scene(GetParam(), 7, SceneOptions{15.0});
  int artifacts = 0;
  std::set<std::string> classes;
  const RayCaster caster(scene.mesh.triangles());
  for (const ObjectTruth& o : scene.objects) {
    EXPECT_TRUE(o.category == "artifact" || o.category == "clutter" || o.category == "rock");
    EXPECT_GT(o.obb_size.minCoeff(), 0.03) << o.id;
    EXPECT_LT(o.obb_size.maxCoeff(), o.category == "rock" ? 3.5 : 2.0) << o.id;
    if (o.category != "artifact") continue;
    ++artifacts;
    classes.insert(o.cls);
    if (o.cls == "vent") continue;
    // The box bottom is on the floor: a ray down from 3 cm above it meets the floor within 6 cm
    // (the floor is rough by about a centimetre). Rays start beside the object's parts.
    const Eigen::Vector3f below =
        (o.center - Eigen::Vector3d(0, 0, 0.5 * o.obb_size.z() - 0.03)).cast<float>();
    RayHit hit;
    ASSERT_TRUE(caster.cast(below, -Eigen::Vector3f::UnitZ(), 0.0F, 5.0F, hit)) << o.id;
    EXPECT_LT(hit.distance_m, 0.06F) << o.id << " " << o.cls;
  }
  EXPECT_GE(artifacts, 6);
  EXPECT_LE(artifacts, 12);
  EXPECT_EQ(classes.size(), 7U);
  EXPECT_GE(scene.path.size(), 10U);
}

TEST_P(SceneKinds, TheSeedReproducesTheSceneAndAnotherSeedChangesIt) {
  const Scene a = generate_scene(GetParam(), 11, SceneOptions{6.0});
  const Scene b = generate_scene(GetParam(), 11, SceneOptions{6.0});
  const Scene c = generate_scene(GetParam(), 12, SceneOptions{6.0});
  ASSERT_EQ(a.mesh.size(), b.mesh.size());
  for (std::size_t i = 0; i < a.mesh.size(); ++i) {
    ASSERT_EQ(a.mesh.triangles()[i].a, b.mesh.triangles()[i].a);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    EXPECT_EQ(a.objects[i].center, b.objects[i].center);
  bool differs = a.objects.size() != c.objects.size();
  for (std::size_t i = 0; !differs && i < a.objects.size(); ++i) {
    differs = a.objects[i].center != c.objects[i].center;
  }
  EXPECT_TRUE(differs);
}

INSTANTIATE_TEST_SUITE_P(AllKinds, SceneKinds,
                         ::testing::Values(SceneKind::kMine, SceneKind::kUrban, SceneKind::kCave),
                         [](const auto& info) { return std::string(scene_kind_name(info.param)); });

TEST(Artifacts, HaveTheirRealSizesAndRetroStrips) {
  Scene scene;
  scene.materials.push_back(Material{});
  Rng rng(1);
  const auto backpack = add_object(scene, "backpack", {0, 0, 0}, 0.3, rng);
  const auto extinguisher = add_object(scene, "fire_extinguisher", {3, 0, 0}, 0.0, rng);
  const auto rope = add_object(scene, "rope", {6, 0, 0}, 0.0, rng);
  const ObjectTruth& b = scene.objects[backpack];
  EXPECT_EQ(b.id, "A01");
  EXPECT_NEAR(b.obb_size.z(), 0.50, 0.01);
  EXPECT_NEAR(b.center.z(), 0.25, 0.01);
  EXPECT_NEAR(b.yaw_rad, 0.3, 1e-9);
  EXPECT_GT(b.reflectivity.at("retro_strip"), 100.0);  // retro-reflective scale
  EXPECT_LT(b.reflectivity.at("fabric"), 100.0);
  EXPECT_NEAR(scene.objects[extinguisher].obb_size.z(), 0.54, 0.01);
  EXPECT_NEAR(scene.objects[extinguisher].obb_size.x(), 0.175, 0.01);  // with the handle
  EXPECT_NEAR(scene.objects[rope].obb_size.x(), 0.41, 0.01);
  EXPECT_NEAR(scene.objects[rope].obb_size.z(), 0.07, 0.005);
  EXPECT_THROW(add_object(scene, "teapot", {0, 0, 0}, 0.0, rng), std::invalid_argument);
}

}  // namespace
}  // namespace sightline::sim
