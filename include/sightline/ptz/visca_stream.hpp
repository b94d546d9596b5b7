#pragma once
// Cuts a VISCA byte stream into frames. A serial line delivers bytes in arbitrary chunks and
// sometimes garbage (line noise, a camera booting, a half frame after a reconnect): the splitter
// keeps at most one frame's worth of bytes, resynchronises on the FF terminator and on a valid
// header, counts what it throws away, and never reads past the span it is given.

#include <array>
#include <cstdint>
#include <span>

#include "sightline/ptz/visca_codec.hpp"

namespace sightline::ptz {

enum class ViscaDirection : std::uint8_t {
  kToController,  // replies: header (camera + 8) << 4, or 88 for the address-set reply
  kToCamera,      // commands: header 8x, x = 1..8
};

class ViscaFrameSplitter {
 public:
  explicit ViscaFrameSplitter(ViscaDirection direction) : direction_(direction) {}

  // Consumes bytes from the front of `input` until one frame is complete. Returns true with
  // `frame` viewing the frame (valid until the next call); false when `input` ran out first.
  bool next(std::span<const std::uint8_t>& input, std::span<const std::uint8_t>& frame);

  void reset() { size_ = 0; }
  std::uint64_t garbage_bytes() const { return garbage_bytes_; }

 private:
  bool header_valid(std::uint8_t byte) const;

  ViscaDirection direction_;
  std::array<std::uint8_t, kViscaMaxFrame> buffer_{};
  std::size_t size_ = 0;
  std::uint64_t garbage_bytes_ = 0;
};

// Splitter plus reply parser: yields well-formed replies, skips everything else.
class ViscaReplyStream {
 public:
  bool next(std::span<const std::uint8_t>& input, ViscaReply& reply);
  void reset() { splitter_.reset(); }
  std::uint64_t garbage_bytes() const { return splitter_.garbage_bytes() + rejected_bytes_; }
  std::uint64_t rejected_frames() const { return rejected_frames_; }

 private:
  ViscaFrameSplitter splitter_{ViscaDirection::kToController};
  std::uint64_t rejected_frames_ = 0;
  std::uint64_t rejected_bytes_ = 0;
};

}  // namespace sightline::ptz
