#include "sightline/sim/lidar_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sightline/sim/rng.hpp"

namespace sightline::sim {

using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {
constexpr std::uint16_t kDataPort = 2368;
constexpr std::uint16_t kPositionPort = 8308;
constexpr double kDegToRad = std::numbers::pi / 180.0;
// Purposes of the counter-based noise draws.
enum Draw : std::uint64_t { kRangeNoise = 1, kDropout = 2, kIntensityNoise = 3 };
}  // namespace

LidarSimulator::LidarSimulator(const Scene& scene, const RayCaster& caster,
                               const LeggedTrajectory& trajectory, const LidarSimOptions& options)
    : scene_(scene),
      caster_(caster),
      trajectory_(trajectory),
      options_(options),
      calibration_(default_calibration(SensorModel::kVlp16)),
      timing_(firing_timing(SensorModel::kVlp16)),
      period_us_(sightline::packet_period_us(SensorModel::kVlp16, ReturnMode::kStrongest)),
      start_us_(std::llround(options.start_time_s * 1e6)),
      hits_(scene.objects.size()) {
  for (int l = 0; l < 16; ++l) {
    const double w = calibration_.lasers[static_cast<std::size_t>(l)].elevation_deg * kDegToRad;
    direction_cos_sin_[static_cast<std::size_t>(l)] =
        Vector3d(std::cos(w), std::sin(w),
                 calibration_.lasers[static_cast<std::size_t>(l)].vertical_offset_m);
  }
}

std::int64_t LidarSimulator::packet_time_us(std::uint64_t index) const {
  return start_us_ + std::llround(static_cast<double>(index) * period_us_);
}

std::uint64_t LidarSimulator::packets_in(double duration_s) const {
  return static_cast<std::uint64_t>(std::floor(duration_s * 1e6 / period_us_));
}

void LidarSimulator::make_packet(std::uint64_t index, DataPacketFields& fields) {
  const std::int64_t t0_us = packet_time_us(index);
  fields.timestamp_us = static_cast<std::uint32_t>(
      ((t0_us % velodyne_layout::kMicrosecondsPerHour) + velodyne_layout::kMicrosecondsPerHour) %
      velodyne_layout::kMicrosecondsPerHour);
  fields.return_mode = ReturnMode::kStrongest;
  fields.product_id = product_id(SensorModel::kVlp16);
  const double rate_deg_per_us = options_.rpm * 360.0 / 60.0 * 1e-6;
  const double t0_rel_us = static_cast<double>(t0_us - start_us_);
  auto azimuth_deg = [&](double rel_us) {
    const double a = std::fmod(options_.start_azimuth_deg + rate_deg_per_us * rel_us, 360.0);
    return a < 0.0 ? a + 360.0 : a;
  };
  const std::uint64_t seed = options_.seed;
  const std::size_t revolution = static_cast<std::size_t>(t0_rel_us * 1e-6 / revolution_period_s());

  for (int b = 0; b < 12; ++b) {
    DataBlock& block = fields.blocks[static_cast<std::size_t>(b)];
    const double block_rel_us =
        t0_rel_us + b * timing_.sequences_per_block * timing_.sequence_period_us;
    block.azimuth_cdeg =
        static_cast<std::uint16_t>(std::lround(azimuth_deg(block_rel_us) * 100.0) % 36000);
    for (int q = 0; q < timing_.sequences_per_block; ++q) {
      const double seq_rel_us = block_rel_us + q * timing_.sequence_period_us;
      // One pose per firing sequence: within its 35 us the robot moves < 0.03 mm.
      const Eigen::Isometry3d pose = trajectory_.pose(options_.start_time_s + seq_rel_us * 1e-6);
      const Eigen::Matrix3f rotation = pose.linear().cast<float>();
      const Vector3f translation = pose.translation().cast<float>();
      for (int l = 0; l < 16; ++l) {
        const int c = q * 16 + l;
        ChannelReturn& ret = block.channels[static_cast<std::size_t>(c)];
        ret = ChannelReturn{};
        const double az = azimuth_deg(seq_rel_us + l * timing_.laser_spacing_us) * kDegToRad;
        const Vector3d& g = direction_cos_sin_[static_cast<std::size_t>(l)];
        const Vector3f dir_lidar(static_cast<float>(g.x() * std::cos(az)),
                                 static_cast<float>(-g.x() * std::sin(az)),
                                 static_cast<float>(g.y()));
        const Vector3f origin =
            rotation * Vector3f(0.0F, 0.0F, static_cast<float>(g.z())) + translation;
        const Vector3f dir = rotation * dir_lidar;
        RayHit hit;
        if (!caster_.cast(origin, dir, 0.05F, static_cast<float>(options_.max_range_m), hit)) {
          continue;
        }
        const std::uint64_t key = index * 384 + static_cast<std::uint64_t>(b * 32 + c);
        const Triangle& tri = caster_.triangles()[hit.triangle];
        const Material& m = scene_.materials[tri.material];
        if (m.no_return) continue;
        if (hash_uniform(seed, key, kDropout) < options_.dropout + m.dropout) continue;
        const double cos_incidence = std::abs(static_cast<double>(hit.normal.dot(dir)));
        if (cos_incidence < 0.03) continue;  // grazing: the echo is too weak
        const double range =
            hit.distance_m + options_.range_noise_m * hash_normal(seed, key, kRangeNoise);
        if (range < options_.min_range_m || range > options_.max_range_m) continue;
        // Intensity: calibrated reflectivity, patchy, falling with incidence angle and range.
        const Vector3f p = origin + hit.distance_m * dir;
        double refl = m.reflectivity;
        if (m.patchiness > 0.0F) {
          const double s = 1.0 / m.patch_scale_m;
          refl *= 1.0 +
                  m.patchiness * value_noise(seed ^ tri.material, p.x() * s, p.y() * s, p.z() * s);
        }
        const double incidence =
            m.retro ? 0.85 + 0.15 * cos_incidence : 0.35 + 0.65 * cos_incidence;
        const double falloff = 1.0 - 0.3 * std::min(1.0, range / options_.max_range_m);
        const double intensity = refl * incidence * falloff +
                                 options_.intensity_noise * hash_normal(seed, key, kIntensityNoise);
        ret.distance = static_cast<std::uint16_t>(
            std::clamp(std::lround(range / calibration_.distance_resolution_m), 1L, 65535L));
        ret.reflectivity = static_cast<std::uint8_t>(std::clamp(std::lround(intensity), 0L, 255L));
        if (tri.object >= 0) {
          auto& per_rev = hits_[static_cast<std::size_t>(tri.object)];
          if (per_rev.size() <= revolution) per_rev.resize(revolution + 1, 0);
          ++per_rev[revolution];
        }
      }
    }
  }
}

void LidarSimulator::run(double duration_s, const PacketSink& sink) {
  DataPacketFields fields;
  DataPayload data;
  PositionPayload position;
  const std::uint64_t count = packets_in(duration_s);
  for (std::uint64_t i = 0; i < count; ++i) {
    make_packet(i, fields);
    encode_data_packet(fields, data);
    // The packet leaves the sensor after its last firing.
    const std::int64_t sent_us = packet_time_us(i + 1);
    sink.on_packet(static_cast<double>(sent_us) * 1e-6, kDataPort, data);
    if (options_.data_packets_per_position_packet > 0 &&
        (i + 1) % static_cast<std::uint64_t>(options_.data_packets_per_position_packet) == 0) {
      const std::int64_t pos_us = sent_us + 100;
      PositionPacketFields pf;
      pf.timestamp_us = static_cast<std::uint32_t>(pos_us % velodyne_layout::kMicrosecondsPerHour);
      pf.nmea = gprmc_sentence(static_cast<double>(pos_us) * 1e-6, options_.latitude_deg,
                               options_.longitude_deg);
      encode_position_packet(pf, position);
      sink.on_packet(static_cast<double>(pos_us) * 1e-6, kPositionPort, position);
    }
  }
}

}  // namespace sightline::sim
