// A short simulated mission decoded by the lead's SensorStream: the points lie on the scene's
// surfaces, the stream sees a healthy VLP-16, and the seed reproduces the bytes.
#include "sightline/sim/lidar_simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "sightline/velodyne/sensor_stream.hpp"

namespace sightline::sim {
namespace {

struct Mission {
  Scene scene;
  RayCaster caster;
  LeggedTrajectory trajectory;
  explicit Mission(SceneKind kind, double start_time_s = 1767225600.0)
      : scene(generate_scene(kind, 5, SceneOptions{8.0})),
        caster(scene.mesh.triangles()),
        trajectory(scene.path, [&] {
          GaitOptions g;
          g.start_time_s = start_time_s;
          return g;
        }()) {}
};

struct Packet {
  double time_s;
  std::uint16_t port;
  std::vector<std::uint8_t> bytes;
};

std::vector<Packet> simulate(Mission& m, const LidarSimOptions& options, double duration_s) {
  LidarSimulator sim(m.scene, m.caster, m.trajectory, options);
  std::vector<Packet> packets;
  sim.run(duration_s,
          PacketSink{[&](double t, std::uint16_t port, std::span<const std::uint8_t> b) {
            packets.push_back({t, port, std::vector<std::uint8_t>(b.begin(), b.end())});
          }});
  return packets;
}

// Distances from decoded world points to the nearest scene triangle (brute force on a sample).
std::vector<float> surface_distances(Mission& m, const std::vector<Packet>& packets,
                                     StreamCounters& counters) {
  SensorStream stream(SensorStreamOptions{});
  std::vector<Eigen::Vector3f> world;
  std::uint32_t index = 0;
  auto on_scan = [&](const Scan& scan) {
    for (std::size_t i = 0; i < scan.points.size(); i += 293) {
      const LidarPoint& p = scan.points[i];
      const Eigen::Isometry3d pose = m.trajectory.pose(p.time_s);
      world.push_back((pose * Eigen::Vector3d(p.x, p.y, p.z)).cast<float>());
    }
  };
  for (const Packet& p : packets) {
    if (p.port == 2368) stream.push(p.bytes, p.time_s, index++, on_scan);
  }
  stream.finish(on_scan);
  counters = stream.counters();
  std::vector<float> distances;
  for (const Eigen::Vector3f& p : world) {
    float best = 1e9F;
    for (const Triangle& t : m.scene.mesh.triangles())
      best = std::min(best, point_triangle_distance(p, t));
    distances.push_back(best);
  }
  std::sort(distances.begin(), distances.end());
  return distances;
}

TEST(LidarSimulator, DecodedPointsLieOnTheSceneSurfaces) {
  Mission m(SceneKind::kMine);
  LidarSimOptions options;
  options.start_time_s = m.trajectory.start_time_s();
  const auto packets = simulate(m, options, 0.15);
  StreamCounters counters;
  const auto d = surface_distances(m, packets, counters);
  ASSERT_GT(d.size(), 100U);
  EXPECT_EQ(counters.malformed_packets, 0U);
  EXPECT_EQ(counters.lost_packets, 0U);
  EXPECT_EQ(counters.model_mismatch_packets, 0U);
  EXPECT_EQ(counters.decoded_packets, 113U);  // 0.15 s / 1.327 ms
  EXPECT_LT(d[d.size() / 2], 0.02F) << "median at the default 8 mm noise";

  options.range_noise_m = 0.0;
  const auto exact = surface_distances(m, simulate(m, options, 0.15), counters);
  EXPECT_LT(exact[exact.size() / 2], 0.003F) << "median without noise: 2 mm quantisation";
  EXPECT_LT(exact[exact.size() * 95 / 100], 0.01F);
}

TEST(LidarSimulator, RunsAtTheVlp16PacketRateWithPositionPackets) {
  Mission m(SceneKind::kUrban);
  LidarSimOptions options;
  options.start_time_s = m.trajectory.start_time_s();
  const auto packets = simulate(m, options, 0.2);
  std::vector<double> data_times;
  int position = 0;
  double previous = 0.0;
  for (const Packet& p : packets) {
    EXPECT_GE(p.time_s, previous);  // pcap order is time order
    previous = p.time_s;
    if (p.port == 2368) {
      EXPECT_EQ(p.bytes.size(), 1206U);
      data_times.push_back(p.time_s);
    } else {
      EXPECT_EQ(p.port, 8308);
      EXPECT_EQ(p.bytes.size(), 512U);
      ++position;
    }
  }
  ASSERT_EQ(data_times.size(), 150U);
  EXPECT_EQ(position, 150 / 14);
  const double rate = (data_times.size() - 1) / (data_times.back() - data_times.front());
  EXPECT_NEAR(rate, 753.5, 0.5);
  SensorStream stream(SensorStreamOptions{});
  std::uint32_t i = 0;
  for (const Packet& p : packets) {
    if (p.port == 2368) stream.push(p.bytes, p.time_s, i++, [](const Scan&) {});
  }
  EXPECT_TRUE(stream.model_verified());
  EXPECT_NEAR(stream.rpm_estimate(), 600.0, 1.0);
  EXPECT_FALSE(stream.warnings().product_mismatch);
}

TEST(LidarSimulator, TheSeedReproducesByteIdenticalPackets) {
  Mission m(SceneKind::kCave);
  LidarSimOptions options;
  options.start_time_s = m.trajectory.start_time_s();
  options.seed = 99;
  const auto a = simulate(m, options, 0.05);
  const auto b = simulate(m, options, 0.05);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].bytes, b[i].bytes) << "packet " << i;
    ASSERT_EQ(a[i].time_s, b[i].time_s);
  }
  options.seed = 100;
  const auto c = simulate(m, options, 0.05);
  EXPECT_NE(a[3].bytes, c[3].bytes);  // the noise follows the seed
}

TEST(LidarSimulator, CountsReturnsOnObjectsPerRevolution) {
  Mission m(SceneKind::kMine);
  LidarSimOptions options;
  options.start_time_s = m.trajectory.start_time_s();
  LidarSimulator sim(m.scene, m.caster, m.trajectory, options);
  sim.run(0.2, PacketSink{[](double, std::uint16_t, std::span<const std::uint8_t>) {}});
  std::uint64_t total = 0;
  for (const auto& per_rev : sim.object_hits()) {
    EXPECT_LE(per_rev.size(), 3U);
    for (auto h : per_rev) total += h;
  }
  EXPECT_GT(total, 100U);  // objects near the start are in view
}

}  // namespace
}  // namespace sightline::sim
