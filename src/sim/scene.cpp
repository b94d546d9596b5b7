#include "sightline/sim/scene.hpp"

#include "placement.hpp"

namespace sightline::sim {

std::string_view scene_kind_name(SceneKind kind) {
  switch (kind) {
    case SceneKind::kUrban:
      return "urban";
    case SceneKind::kCave:
      return "cave";
    case SceneKind::kMine:
      break;
  }
  return "mine";
}

std::optional<SceneKind> parse_scene_kind(std::string_view name) {
  if (name == "mine") return SceneKind::kMine;
  if (name == "urban") return SceneKind::kUrban;
  if (name == "cave") return SceneKind::kCave;
  return std::nullopt;
}

Scene generate_scene(SceneKind kind, std::uint64_t seed, const SceneOptions& options) {
  Scene scene;
  scene.kind = kind;
  scene.seed = seed;
  switch (kind) {
    case SceneKind::kMine:
      detail::generate_tunnel_scene(scene, options, false);
      break;
    case SceneKind::kCave:
      detail::generate_tunnel_scene(scene, options, true);
      break;
    case SceneKind::kUrban:
      detail::generate_urban_scene(scene, options);
      break;
  }
  return scene;
}

}  // namespace sightline::sim
