#pragma once
// Internal: finding floors and walls in a half-built scene by ray casting, so that objects rest
// on the real (rough) surfaces instead of on nominal planes.

#include <Eigen/Core>
#include <optional>

#include "sightline/sim/ray_caster.hpp"
#include "sightline/sim/scene.hpp"

namespace sightline::sim::detail {

// Floor height below (x, y), searching down from z_above; z_fallback if nothing is hit.
inline double floor_z(const RayCaster& caster, double x, double y, double z_above,
                      double z_fallback) {
  RayHit hit;
  const Eigen::Vector3f origin(static_cast<float>(x), static_cast<float>(y),
                               static_cast<float>(z_above));
  if (caster.cast(origin, -Eigen::Vector3f::UnitZ(), 0.0F, 20.0F, hit)) {
    return z_above - hit.distance_m;
  }
  return z_fallback;
}

// Distance from `origin` to the first surface along the horizontal unit `direction`.
inline std::optional<double> distance_along(const RayCaster& caster, const Eigen::Vector3d& origin,
                                            const Eigen::Vector3d& direction) {
  RayHit hit;
  if (!caster.cast(origin.cast<float>(), direction.normalized().cast<float>(), 0.0F, 50.0F, hit)) {
    return std::nullopt;
  }
  return hit.distance_m;
}

void generate_tunnel_scene(Scene& scene, const SceneOptions& options, bool cave);
void generate_urban_scene(Scene& scene, const SceneOptions& options);

}  // namespace sightline::sim::detail
