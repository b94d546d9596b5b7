// Speed of the mission simulator: BVH build, raw ray casts and whole VLP-16 packets
// (384 firings ray-cast from their own poses, intensity model, encoding) per scene kind.
#include <benchmark/benchmark.h>

#include "sightline/sim/lidar_simulator.hpp"
#include "sightline/sim/rng.hpp"

namespace {

using namespace sightline::sim;

const Scene& scene_of(int kind) {
  static const Scene scenes[3] = {generate_scene(SceneKind::kMine, 1, SceneOptions{40.0}),
                                  generate_scene(SceneKind::kUrban, 1, SceneOptions{40.0}),
                                  generate_scene(SceneKind::kCave, 1, SceneOptions{40.0})};
  return scenes[kind];
}

void BM_BuildBvh(benchmark::State& state) {
  const Scene& scene = scene_of(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    RayCaster caster(scene.mesh.triangles());
    benchmark::DoNotOptimize(caster.node_count());
  }
  state.counters["triangles"] = static_cast<double>(scene.mesh.size());
}
BENCHMARK(BM_BuildBvh)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Rays in all directions from points along the walk.
void BM_CastRays(benchmark::State& state) {
  const Scene& scene = scene_of(static_cast<int>(state.range(0)));
  const RayCaster caster(scene.mesh.triangles());
  std::vector<Eigen::Vector3f> origins, dirs;
  Rng rng(3);
  for (int i = 0; i < 4096; ++i) {
    const auto& p = scene.path[static_cast<std::size_t>(i) % scene.path.size()];
    origins.push_back((p + Eigen::Vector3d(0, 0, 0.7)).cast<float>());
    dirs.push_back(Eigen::Vector3f(static_cast<float>(rng.normal()),
                                   static_cast<float>(rng.normal()),
                                   static_cast<float>(0.3 * rng.normal()))
                       .normalized());
  }
  std::size_t i = 0;
  RayHit hit;
  for (auto _ : state) {
    benchmark::DoNotOptimize(caster.cast(origins[i], dirs[i], 0.05F, 100.0F, hit));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CastRays)->Arg(0)->Arg(1)->Arg(2);

// One data packet: 384 firings, poses, intensities. 753.5 of these make a second of mission.
void BM_SimulatePacket(benchmark::State& state) {
  const Scene& scene = scene_of(static_cast<int>(state.range(0)));
  const RayCaster caster(scene.mesh.triangles());
  const LeggedTrajectory traj(scene.path, GaitOptions{.start_time_s = 1767225600.0});
  LidarSimulator sim(scene, caster, traj, LidarSimOptions{});
  DataPacketFields fields;
  DataPayload bytes;
  std::uint64_t index = 0;
  for (auto _ : state) {
    sim.make_packet(index, fields);
    encode_data_packet(fields, bytes);
    benchmark::DoNotOptimize(bytes.data());
    index = (index + 1) % 40000;  // about 53 s of walk
  }
  state.SetItemsProcessed(state.iterations() * 384);
  state.counters["mission_s_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) / 753.5, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatePacket)->Arg(0)->Arg(1)->Arg(2);

}  // namespace
