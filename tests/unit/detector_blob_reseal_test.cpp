// Corruption past the CRC for detector blobs: bytes changed and the CRC recomputed ("re-sealed";
// in a bundle the changed member's own CRC too, then the container's) must each be rejected by
// DetectorModel::open / Detector::init, or detect() on a small frame must return a Status or
// detections that are finite, of positive size, from an existing member and within the
// candidate limit. No crash (this test runs in the asan preset as well).
//
// Blobs: the fuzz seeds (3-tree detector, 2-member bundle of them) at every byte with every
// single-bit flip, and the shipped ubd_upperbody_b.ubm (detector) and ubd_default.ubm (3-member
// bundle) at a seeded sample of positions, each with three patterns (one bit, the top bit, the
// whole byte). The tallies are printed for the README's reliability table. UBD_RESEAL_POSITIONS
// sets the sample size (default 1000; the cross builds, under qemu, use fewer: tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/crc32.h"
#include "engine/detect/bundle_format.h"
#include "engine/detect/detector.h"
#include "engine/detect/detector_model.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

constexpr int kFrameSide = 160;        // fits the 128x64 windows of the shipped members
constexpr std::size_t kCrcField = 24;  // header offset of payload_crc32 (BLOB_FORMAT.md)

struct Frame {
  std::vector<std::uint8_t> px;
  ImageView view;
};

// Smooth gradients plus noise: edges in every orientation, so that cascades pass some windows.
Frame test_frame() {
  Frame f;
  f.px.resize(static_cast<std::size_t>(kFrameSide) * kFrameSide * 3);
  std::mt19937 rng(11);
  for (int y = 0; y < kFrameSide; ++y)
    for (int x = 0; x < kFrameSide; ++x)
      for (int c = 0; c < 3; ++c)
        f.px[(static_cast<std::size_t>(y) * kFrameSide + x) * 3 + c] = static_cast<std::uint8_t>(
            ((x * (c + 1) + y * (3 - c)) & 255) / 2 + (rng() & 63));
  f.view = ImageView{f.px.data(), kFrameSide, kFrameSide, kFrameSide * 3, PixelFormat::kRgb8};
  return f;
}

// A member blob inside a bundle: where its bytes start, and how many (from the unchanged table).
struct Span {
  std::size_t begin = 0, size = 0;
};

// The member blobs' spans of an unchanged bundle (empty for a plain detector blob).
std::vector<Span> member_spans(const std::vector<std::uint8_t>& blob) {
  std::vector<Span> spans;
  blob::BlobHeader h{};
  std::memcpy(&h, blob.data(), sizeof h);
  if (h.model_kind != blob::kKindDetectorBundle) return spans;
  std::size_t members_at = 0, blobs_at = 0, member_count = 0;
  for (std::uint32_t i = 0; i < h.section_count; ++i) {
    blob::BlobSectionEntry e{};
    std::memcpy(&e, blob.data() + h.section_table_offset + i * sizeof e, sizeof e);
    if (e.id == bundle_blob::kMembers) members_at = e.offset, member_count = e.count;
    if (e.id == bundle_blob::kMemberBlobs) blobs_at = e.offset;
  }
  for (std::size_t m = 0; m < member_count; ++m) {
    bundle_blob::BundleMember entry{};
    std::memcpy(&entry, blob.data() + members_at + m * sizeof entry, sizeof entry);
    // The table of an unchanged bundle: every member lies inside the blob, so its 64-bit offset
    // and size fit a 32-bit size_t too.
    const std::uint64_t end = std::uint64_t{blobs_at} + entry.offset + entry.size;
    EXPECT_LE(end, blob.size()) << "member " << m;
    spans.push_back(Span{static_cast<std::size_t>(blobs_at + entry.offset), static_cast<std::size_t>(entry.size)});
  }
  return spans;
}

void seal(std::uint8_t* bytes, std::size_t size) {
  const std::uint32_t crc = crc32(bytes + blob::kCrcStart, size - blob::kCrcStart);
  std::memcpy(bytes + kCrcField, &crc, 4);
}

struct Tally {
  int trials = 0, rejected_open = 0, rejected_init = 0, detect_status = 0, accepted = 0, changed = 0;
};

class Runner {
 public:
  explicit Runner(const std::vector<std::uint8_t>& blob)
      : blob_(blob), spans_(member_spans(blob)), storage_(blob.size() / 8 + 1), frame_(test_frame()) {
    std::memcpy(storage_.data(), blob_.data(), blob_.size());
    EXPECT_EQ(run(&base_), Outcome::kDetected) << "the unchanged blob must detect";
  }

  // The CRC fields are overwritten by the re-seal: changing them tests nothing.
  bool is_crc_field(std::size_t pos) const {
    if (pos >= kCrcField && pos < kCrcField + 4) return true;
    for (const Span& s : spans_)
      if (pos >= s.begin + kCrcField && pos < s.begin + kCrcField + 4) return true;
    return false;
  }

  void trial(std::size_t pos, std::uint8_t pattern, Tally* t) {
    auto* bytes = reinterpret_cast<std::uint8_t*>(storage_.data());
    std::memcpy(bytes, blob_.data(), blob_.size());
    bytes[pos] ^= pattern;
    for (const Span& s : spans_)
      if (pos >= s.begin && pos < s.begin + s.size) seal(bytes + s.begin, s.size);
    seal(bytes, blob_.size());
    ++t->trials;
    std::vector<Detection> found;
    const Outcome o = run(&found);
    if (o == Outcome::kRejectedOpen) ++t->rejected_open;
    if (o == Outcome::kRejectedInit) ++t->rejected_init;
    if (o == Outcome::kDetectStatus) ++t->detect_status;
    if (o != Outcome::kDetected) return;
    ++t->accepted;
    if (!same(found, base_)) ++t->changed;
  }

 private:
  enum class Outcome { kRejectedOpen, kRejectedInit, kDetectStatus, kDetected };

  Outcome run(std::vector<Detection>* found) {
    DetectorModel model;
    if (model.open(storage_.data(), blob_.size()) != Status::kOk) {
      EXPECT_NE(model.error()[0], '\0') << "a rejection names its reason";
      return Outcome::kRejectedOpen;
    }
    const DetectorLimits limits;
    const std::size_t bytes = Detector::arena_bytes(model, kFrameSide, kFrameSide, limits);
    // Every field is bounded, so no accepted model may ask for an absurd arena for a small frame.
    EXPECT_LE(bytes, std::size_t{256} << 20);
    if (bytes == 0 || bytes > (std::size_t{256} << 20)) return Outcome::kRejectedInit;
    if (arena_.size() < bytes) arena_.resize(bytes);
    Detector det;
    if (det.init(model, kFrameSide, kFrameSide, arena_.data(), bytes, limits) != Status::kOk)
      return Outcome::kRejectedInit;
    Detections out;
    if (const Status s = det.detect(frame_.view, &out); s != Status::kOk) {
      // What a valid model may answer on a frame: no window fits (a changed window or minimum
      // level size), or more windows pass than the limit (a changed cascade). Never a bug status.
      EXPECT_TRUE(s == Status::kFrameTooSmall || s == Status::kOutputTooSmall) << static_cast<int>(s);
      return Outcome::kDetectStatus;
    }
    EXPECT_GE(out.count, 0);
    EXPECT_LE(out.count, limits.max_candidates);
    for (int i = 0; i < out.count; ++i) {
      const Detection& d = out.items[i];
      check_box(d.box);
      check_box(d.source);
      EXPECT_TRUE(std::isfinite(d.score)) << d.score;
      EXPECT_GE(d.member, 0);
      EXPECT_LT(d.member, model.member_count());
    }
    found->assign(out.items, out.items + out.count);
    return Outcome::kDetected;
  }

  static void check_box(const Box& b) {
    EXPECT_TRUE(std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(b.w) && std::isfinite(b.h))
        << b.x << " " << b.y << " " << b.w << " " << b.h;
    EXPECT_GT(b.w, 0.f);
    EXPECT_GT(b.h, 0.f);
  }

  static bool same(const std::vector<Detection>& a, const std::vector<Detection>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::memcmp(&a[i].box, &b[i].box, sizeof(Box)) != 0 || a[i].score != b[i].score) return false;
    return true;
  }

  const std::vector<std::uint8_t>& blob_;
  std::vector<Span> spans_;
  std::vector<std::uint64_t> storage_;  // 8-byte aligned, as the section views need
  std::vector<std::uint8_t> arena_;
  Frame frame_;
  std::vector<Detection> base_;
};

void report(const char* name, std::size_t size, const Tally& t) {
  std::printf(
      "%s (%zu bytes): %d re-sealed changes, %d rejected at open, %d at init, %d detect() statuses, "
      "%d accepted (%d of them change the detections)\n",
      name, size, t.trials, t.rejected_open, t.rejected_init, t.detect_status, t.accepted, t.changed);
}

std::vector<std::uint8_t> load(const std::string& relative) {
  std::vector<std::uint8_t> b = test::read_bytes(test::data_path(relative));
  EXPECT_GE(b.size(), 64u) << relative;
  return b;
}

// Every byte, every one of its 8 single-bit flips.
Tally every_bit(const std::vector<std::uint8_t>& blob) {
  Runner r(blob);
  Tally t;
  for (std::size_t pos = 0; pos < blob.size(); ++pos) {
    if (r.is_crc_field(pos)) continue;
    for (int bit = 0; bit < 8; ++bit) r.trial(pos, static_cast<std::uint8_t>(1u << bit), &t);
  }
  return t;
}

// `positions` seeded positions, each with one of the low 7 bits, the top bit and the whole byte.
Tally sampled(const std::vector<std::uint8_t>& blob, int positions, unsigned seed) {
  Runner r(blob);
  Tally t;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> where(0, blob.size() - 1);
  for (int n = 0; n < positions;) {
    const std::size_t pos = where(rng);
    if (r.is_crc_field(pos)) continue;
    ++n;
    const std::uint8_t low_bit = static_cast<std::uint8_t>(1u << (rng() % 7));
    for (std::uint8_t pattern : {low_bit, std::uint8_t{0x80}, std::uint8_t{0xff}}) r.trial(pos, pattern, &t);
  }
  return t;
}

int sample_positions() {
  const char* env = std::getenv("UBD_RESEAL_POSITIONS");
  const int n = env ? std::atoi(env) : 1000;
  return n > 0 ? n : 1000;
}

// Every bit of a checked-in seed (tests/fuzz/seeds/<name>) flipped and re-sealed: some flips
// must be refused by open().
void check_every_bit_of_seed(const std::string& name) {
  const std::vector<std::uint8_t> blob = load("fuzz/seeds/" + name);
  const Tally t = every_bit(blob);
  report(name.c_str(), blob.size(), t);
  EXPECT_GT(t.rejected_open, 0);
}

// Three flips at each of sample_positions() positions of a shipped blob (models/shipped/<name>).
void check_sampled_shipped(const std::string& name, unsigned rng_seed) {
  const std::vector<std::uint8_t> blob = load("../models/shipped/" + name);
  const int positions = sample_positions();
  const Tally t = sampled(blob, positions, rng_seed);
  report(name.c_str(), blob.size(), t);
  EXPECT_EQ(t.trials, 3 * positions);
  EXPECT_GT(t.rejected_open, 0);
}

TEST(DetectorBlobReseal, EveryBitOfTheTinyDetector) { check_every_bit_of_seed("detector_3_trees.ubm"); }

TEST(DetectorBlobReseal, EveryBitOfTheTinyGeneralDetector) { check_every_bit_of_seed("detector_3_trees_general.ubm"); }

TEST(DetectorBlobReseal, EveryBitOfTheTinyBundle) { check_every_bit_of_seed("bundle_3_trees_2_members.ubm"); }

TEST(DetectorBlobReseal, SampledShippedDetector) { check_sampled_shipped("ubd_upperbody_b.ubm", 13); }

TEST(DetectorBlobReseal, SampledShippedBundle) { check_sampled_shipped("ubd_default.ubm", 17); }

}  // namespace
}  // namespace ubd
