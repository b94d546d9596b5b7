// The splitter must survive what a serial line delivers: chunks of any size, noise, half frames
// and overlong runs, and never read past the span it is given (ASan checks the latter).
#include "sightline/ptz/visca_stream.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace sightline::ptz {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::vector<ViscaReply> drain(ViscaReplyStream& stream, const Bytes& bytes, std::size_t chunk) {
  std::vector<ViscaReply> out;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    // Copy each chunk into its own exact-size heap block so an over-read trips ASan.
    const std::size_t n = std::min(chunk, bytes.size() - at);
    auto block = std::make_unique<std::uint8_t[]>(n);
    std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(at), n, block.get());
    std::span<const std::uint8_t> input{block.get(), n};
    ViscaReply r;
    while (stream.next(input, r)) out.push_back(r);
    EXPECT_TRUE(input.empty());
  }
  return out;
}

TEST(ViscaReplyStream, SplitsBackToBackRepliesInAnyChunking) {
  const Bytes bytes{0x90, 0x41, 0xFF, 0x90, 0x51, 0xFF, 0x90, 0x50, 0x00,
                    0x01, 0x02, 0x03, 0xFF, 0x90, 0x60, 0x02, 0xFF};
  for (std::size_t chunk = 1; chunk <= bytes.size(); ++chunk) {
    ViscaReplyStream stream;
    const auto replies = drain(stream, bytes, chunk);
    ASSERT_EQ(replies.size(), 4U) << "chunk " << chunk;
    EXPECT_EQ(replies[0].kind, ViscaReplyKind::kAck);
    EXPECT_EQ(replies[1].kind, ViscaReplyKind::kCompletion);
    EXPECT_EQ(replies[2].payload_size, 4);
    EXPECT_EQ(replies[3].error, ViscaError::kSyntax);
    EXPECT_EQ(stream.garbage_bytes(), 0U);
  }
}

TEST(ViscaReplyStream, ResynchronisesAfterGarbage) {
  // Noise without a header, a header-like byte (0xA0) glued to a real reply, a lone FF, an
  // overlong run with no terminator, then a good completion.
  Bytes bytes{0x00, 0x13, 0x37, 0xA0, 0x90, 0x41, 0xFF, 0xFF, 0x12};
  for (int i = 0; i < 40; ++i) bytes.push_back(static_cast<std::uint8_t>(0x90 + (i % 2)));
  const Bytes tail{0x90, 0x52, 0xFF};
  bytes.insert(bytes.end(), tail.begin(), tail.end());
  for (std::size_t chunk : {1U, 3U, 7U, 64U}) {
    ViscaReplyStream stream;
    const auto replies = drain(stream, bytes, chunk);
    ASSERT_EQ(replies.size(), 2U) << "chunk " << chunk;
    EXPECT_EQ(replies[0].kind, ViscaReplyKind::kAck);
    EXPECT_EQ(replies[0].socket, 1);
    EXPECT_EQ(replies[1].kind, ViscaReplyKind::kCompletion);
    EXPECT_EQ(replies[1].socket, 2);
    EXPECT_GT(stream.garbage_bytes(), 40U);
  }
}

TEST(ViscaReplyStream, TruncatedFrameWaitsAndAMalformedFrameIsRejected) {
  ViscaReplyStream stream;
  const Bytes half{0x90, 0x50, 0x0F, 0x07};
  EXPECT_TRUE(drain(stream, half, 2).empty());
  const Bytes rest{0x02, 0x05, 0x00, 0x04, 0x0B, 0x00, 0xFF};
  const auto replies = drain(stream, rest, 3);
  ASSERT_EQ(replies.size(), 1U);
  EXPECT_EQ(replies[0].payload_size, 8);
  // An error reply with an unknown code is not a reply: counted, skipped.
  ViscaReplyStream other;
  EXPECT_TRUE(drain(other, Bytes{0x90, 0x60, 0x99, 0xFF}, 4).empty());
  EXPECT_EQ(other.rejected_frames(), 1U);
}

TEST(ViscaCommandSplitter, FindsCommandsForTheCamera) {
  ViscaFrameSplitter splitter{ViscaDirection::kToCamera};
  const Bytes bytes{0x55, 0x81, 0x09, 0x06, 0x12, 0xFF, 0x90, 0x41, 0xFF};
  std::span<const std::uint8_t> input{bytes};
  std::span<const std::uint8_t> frame;
  ASSERT_TRUE(splitter.next(input, frame));
  EXPECT_EQ(Bytes(frame.begin(), frame.end()), (Bytes{0x81, 0x09, 0x06, 0x12, 0xFF}));
  EXPECT_FALSE(splitter.next(input, frame));  // a reply header is not a command header
  EXPECT_EQ(splitter.garbage_bytes(), 4U);
}

}  // namespace
}  // namespace sightline::ptz
