// The blob reader against blobs assembled byte by byte here, independently of the writer,
// so a shared misunderstanding of the format between writer and reader cannot hide.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/blob_reader.h"
#include "engine/blob/crc32.h"

namespace ubd {
namespace {

// A 64-byte aligned byte buffer (sections must be aligned in memory for typed views).
struct AlignedBytes {
  std::vector<std::uint64_t> storage;  // over-allocated; we index bytes from an aligned start
  std::uint8_t* data = nullptr;
  std::size_t size = 0;
  explicit AlignedBytes(std::size_t n) : storage((n + 128) / 8 + 1, 0), size(n) {
    auto addr = reinterpret_cast<std::uintptr_t>(storage.data());
    data = reinterpret_cast<std::uint8_t*>((addr + 63) / 64 * 64);
  }
};

// Two sections: id 7 = four floats, id 9 = three u16.
AlignedBytes make_blob(std::uint32_t kind = blob::kKindDetector) {
  const std::size_t s0 = 128, s1 = 192, total = 256;
  AlignedBytes b(total);
  blob::BlobHeader h{};
  std::memcpy(h.magic, blob::kMagic, 8);
  h.format_version = blob::kFormatVersion;
  h.model_kind = kind;
  h.total_size = total;
  h.section_count = 2;
  h.section_table_offset = 64;
  blob::BlobSectionEntry e0{7, 4, s0, 4, 0}, e1{9, 2, s1, 3, 0};
  std::memcpy(b.data + 64, &e0, 32);
  std::memcpy(b.data + 96, &e1, 32);
  const float f[4] = {1.5f, -2.f, 3.25f, 0.f};
  const std::uint16_t u[3] = {10, 20, 30};
  std::memcpy(b.data + s0, f, sizeof f);
  std::memcpy(b.data + s1, u, sizeof u);
  std::memcpy(b.data, &h, 64);
  const std::uint32_t crc = crc32(b.data + 28, total - 28);
  std::memcpy(b.data + 24, &crc, 4);
  return b;
}

void reseal(AlignedBytes& b) {
  const std::uint32_t crc = crc32(b.data + 28, b.size - 28);
  std::memcpy(b.data + 24, &crc, 4);
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  // "123456789" -> 0xCBF43926 is the published check value of CRC-32/IEEE.
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("12345", 5, 0), crc32("12345", 5));
  EXPECT_EQ(crc32("6789", 4, crc32("12345", 5)), 0xCBF43926u);
}

TEST(BlobReader, OpensAValidBlobAndViewsSectionsInPlace) {
  AlignedBytes b = make_blob();
  BlobReader r;
  ASSERT_EQ(r.open(b.data, b.size, blob::kKindDetector), Status::kOk) << r.error();
  EXPECT_EQ(r.section_count(), 2);
  const float* f = nullptr;
  std::size_t n = 0;
  ASSERT_EQ(r.section_array(7, &f, &n), Status::kOk);
  EXPECT_EQ(n, 4u);
  EXPECT_EQ(reinterpret_cast<const std::uint8_t*>(f), b.data + 128);  // no copy
  EXPECT_FLOAT_EQ(f[2], 3.25f);
  const std::uint16_t* u = nullptr;
  ASSERT_EQ(r.section_array(9, &u, &n), Status::kOk);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(u[2], 30);
}

TEST(BlobReader, TypedViewChecksIdAndElementSize) {
  AlignedBytes b = make_blob();
  BlobReader r;
  ASSERT_EQ(r.open(b.data, b.size, 0), Status::kOk);
  const double* d = nullptr;
  std::size_t n = 0;
  EXPECT_EQ(r.section_array(7, &d, &n), Status::kBadModel);
  EXPECT_NE(std::string(r.error()).find("4-byte elements"), std::string::npos) << r.error();
  const float* f = nullptr;
  EXPECT_EQ(r.section_array(8, &f, &n), Status::kBadModel);
  EXPECT_NE(std::string(r.error()).find("missing"), std::string::npos) << r.error();
}

struct Corruption {
  const char* name;
  void (*apply)(AlignedBytes&);
  bool reseal;
  const char* message;
};

const Corruption kCorruptions[] = {
    {"magic", [](AlignedBytes& b) { b.data[0] = 'X'; }, false, "bad magic"},
    {"version", [](AlignedBytes& b) { b.data[8] = 2; }, false, "format version 2"},
    {"kind", [](AlignedBytes& b) { b.data[12] = 2; }, false, "model kind 2, expected 1"},
    {"reserved header", [](AlignedBytes& b) { b.data[50] = 1; }, true, "reserved header"},
    {"table offset", [](AlignedBytes& b) { b.data[32] = 128; }, true, "section table at offset"},
    {"section count", [](AlignedBytes& b) { b.data[28] = 200; }, true, "200 sections"},
    {"table past end", [](AlignedBytes& b) { b.data[28] = 7; }, true, "runs past the end"},
    {"zero element size", [](AlignedBytes& b) { std::memset(b.data + 64 + 4, 0, 4); }, true, "element size 0"},
    {"misaligned offset", [](AlignedBytes& b) { b.data[64 + 8] = 130; }, true, "not 64-byte aligned"},
    {"overlap", [](AlignedBytes& b) { b.data[96 + 8] = 128; }, true, "overlaps"},
    {"huge count", [](AlignedBytes& b) { std::memset(b.data + 96 + 16, 0xFF, 8); }, true, "do not fit"},
    {"count past end", [](AlignedBytes& b) { b.data[96 + 16] = 33; }, true, "do not fit"},
    {"offset past end", [](AlignedBytes& b) { b.data[96 + 9] = 1; }, true, "past the end"},
    {"duplicate id", [](AlignedBytes& b) { b.data[96] = 7; }, true, "appears twice"},
    {"reserved entry", [](AlignedBytes& b) { b.data[64 + 24] = 1; }, true, "reserved field"},
    {"payload byte", [](AlignedBytes& b) { b.data[130] ^= 0x40; }, false, "CRC mismatch"},
    {"padding byte", [](AlignedBytes& b) { b.data[250] ^= 0x01; }, false, "CRC mismatch"},
    {"crc itself", [](AlignedBytes& b) { b.data[24] ^= 0x80; }, false, "CRC mismatch"},
};

TEST(BlobReader, RejectsEachCorruptionWithItsOwnMessage) {
  for (const Corruption& c : kCorruptions) {
    AlignedBytes b = make_blob();
    c.apply(b);
    if (c.reseal) reseal(b);
    BlobReader r;
    EXPECT_EQ(r.open(b.data, b.size, blob::kKindDetector), Status::kBadModel) << c.name;
    EXPECT_NE(std::string(r.error()).find(c.message), std::string::npos) << c.name << ": " << r.error();
    EXPECT_FALSE(r.valid()) << c.name;
  }
}

TEST(BlobReader, RejectsEveryTruncationAndNull) {
  AlignedBytes b = make_blob();
  for (std::size_t n = 0; n < b.size; ++n) {
    BlobReader r;
    EXPECT_EQ(r.open(b.data, n, 0), Status::kBadModel) << n;
    EXPECT_GT(std::strlen(r.error()), 0u);
  }
  BlobReader r;
  EXPECT_EQ(r.open(nullptr, 256, 0), Status::kBadModel);
}

TEST(BlobReader, EveryFlippedBitIsDetected) {
  const AlignedBytes good = make_blob();
  for (std::size_t i = 0; i < good.size; ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      AlignedBytes b = make_blob();
      b.data[i] ^= static_cast<std::uint8_t>(1u << bit);
      BlobReader r;
      EXPECT_EQ(r.open(b.data, b.size, blob::kKindDetector), Status::kBadModel) << "byte " << i << " bit " << bit;
    }
  }
}

}  // namespace
}  // namespace ubd
