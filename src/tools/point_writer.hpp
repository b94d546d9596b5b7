#pragma once
// Writes decoded scans as CSV (columns fixed: scan,packet,firing,x,y,z,intensity,ring,time,
// azimuth,return) or binary little-endian PLY.

#include <cstdint>
#include <cstdio>
#include <string>

#include "sightline/velodyne/scan.hpp"

namespace sightline::tools {

class PointWriter {
 public:
  // The format follows the file name's extension: .csv or .ply. Throws on other names or
  // when the file cannot be created.
  explicit PointWriter(const std::string& path);
  ~PointWriter();
  PointWriter(const PointWriter&) = delete;
  PointWriter& operator=(const PointWriter&) = delete;

  void write(const Scan& scan);
  // Completes the file (PLY needs the final vertex count in its header).
  void close();
  std::uint64_t points_written() const { return points_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  bool ply_ = false;
  long vertex_count_offset_ = 0;
  std::uint64_t points_ = 0;
};

const char* return_type_name(ReturnType type);

}  // namespace sightline::tools
