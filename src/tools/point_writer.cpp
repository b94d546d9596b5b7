#include "point_writer.hpp"

#include <fmt/format.h>

#include <cstring>
#include <stdexcept>

namespace sightline::tools {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Room for the largest vertex count, so the header can be patched in place at close().
constexpr int kCountWidth = 12;

template <class T>
void append(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // x86-64 and aarch64 are little-endian, as PLY asks
  out.append(bytes, sizeof(T));
}

}  // namespace

const char* return_type_name(ReturnType type) {
  switch (type) {
    case ReturnType::kLast:
      return "last";
    case ReturnType::kBoth:
      return "both";
    case ReturnType::kStrongest:
      break;
  }
  return "strongest";
}

PointWriter::PointWriter(const std::string& path) : path_(path) {
  if (ends_with(path, ".ply")) {
    ply_ = true;
  } else if (!ends_with(path, ".csv")) {
    throw std::runtime_error("--out " + path + ": the file name must end in .csv or .ply");
  }
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  }
  if (ply_) {
    std::fputs(
        "ply\nformat binary_little_endian 1.0\ncomment sightline decode; LiDAR frame "
        "REP 103, metres\nelement vertex ",
        file_);
    vertex_count_offset_ = std::ftell(file_);
    std::fprintf(file_, "%-*d\n", kCountWidth, 0);
    std::fputs(
        "property float x\nproperty float y\nproperty float z\nproperty uchar intensity\n"
        "property uchar ring\nproperty double time\nproperty float azimuth\n"
        "property uchar return\nproperty uint scan\nend_header\n",
        file_);
  } else {
    std::fputs("scan,packet,firing,x,y,z,intensity,ring,time,azimuth,return\n", file_);
  }
}

PointWriter::~PointWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void PointWriter::write(const Scan& scan) {
  std::string out;
  out.reserve(scan.points.size() * (ply_ ? 30 : 96));
  for (const ScanFiring& f : scan.firings) {
    for (std::uint32_t i = 0; i < f.point_count; ++i) {
      const LidarPoint& p = scan.points[f.first_point + i];
      if (ply_) {
        append(out, p.x);
        append(out, p.y);
        append(out, p.z);
        append(out, p.intensity);
        append(out, p.ring);
        append(out, p.time_s);
        append(out, p.azimuth_deg);
        append(out, static_cast<std::uint8_t>(p.return_type));
        append(out, static_cast<std::uint32_t>(scan.index));
      } else {
        fmt::format_to(std::back_inserter(out),
                       "{},{},{},{:.6f},{:.6f},{:.6f},{},{},{:.6f},{:.4f},{}\n", scan.index,
                       f.packet_index, static_cast<int>(p.firing), p.x, p.y, p.z,
                       static_cast<int>(p.intensity), static_cast<int>(p.ring), p.time_s,
                       p.azimuth_deg, return_type_name(p.return_type));
      }
    }
    points_ += f.point_count;
  }
  if (std::fwrite(out.data(), 1, out.size(), file_) != out.size()) {
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
}

void PointWriter::close() {
  if (file_ == nullptr) return;
  if (ply_) {
    std::fseek(file_, vertex_count_offset_, SEEK_SET);
    std::fprintf(file_, "%-*llu", kCountWidth, static_cast<unsigned long long>(points_));
  }
  const bool failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed) throw std::runtime_error("cannot finish " + path_ + ": " + std::strerror(errno));
}

}  // namespace sightline::tools
