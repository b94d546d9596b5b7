#pragma once
// Byte layout of Velodyne data and position packets (UDP payloads), read with explicit
// little-endian loads: no overlay structs over the wire buffer.

#include <cstddef>
#include <cstdint>

namespace sightline::velodyne_layout {

inline constexpr std::size_t kDataPacketSize = 1206;
inline constexpr int kBlocksPerPacket = 12;
inline constexpr std::size_t kBlockSize = 100;
inline constexpr int kChannelsPerBlock = 32;
inline constexpr std::size_t kChannelSize = 3;  // distance u16 + reflectivity u8
inline constexpr std::size_t kBlockAzimuthOffset = 2;
inline constexpr std::size_t kBlockChannelsOffset = 4;
inline constexpr std::size_t kTimestampOffset = 1200;
inline constexpr std::size_t kReturnModeOffset = 1204;
inline constexpr std::size_t kProductIdOffset = 1205;
// Block flag bytes FF EE read as a little-endian u16.
inline constexpr std::uint16_t kUpperBlockFlag = 0xEEFF;
inline constexpr std::uint16_t kAzimuthUnitsPerTurn = 36000;  // 0.01 deg units

inline constexpr std::size_t kPositionPacketSize = 512;
inline constexpr std::size_t kPositionTimestampOffset = 0xC6;
inline constexpr std::size_t kPositionPpsOffset = 0xCA;
inline constexpr std::size_t kPositionNmeaOffset = 0xCE;
inline constexpr std::size_t kPositionNmeaMaxSize = 128;

inline constexpr std::uint32_t kMicrosecondsPerHour = 3'600'000'000U;

inline std::uint16_t load_u16le(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t load_u32le(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
inline void store_u16le(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFF);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void store_u32le(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF);
}

}  // namespace sightline::velodyne_layout
