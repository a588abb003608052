// Bad input to ChannelComputer and Pyramid: a clear status, no crash, nothing written
// outside the arena (guard bytes here, ASan in the sanitizer preset). And the input
// variants that must be equivalent: pixel orders, row strides, grey frames for LUV models.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "engine/channels/channels.h"
#include "engine/channels/pyramid.h"
#include "engine/channels/pyramid_scales.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

constexpr std::uint8_t kGuard = 0xA5;
constexpr std::size_t kGuardBytes = 256;

// An arena buffer followed by guard bytes that no call may touch.
struct GuardedArena {
  explicit GuardedArena(std::size_t bytes) : storage(bytes + kGuardBytes, 0), size(bytes) {
    std::memset(storage.data() + size, kGuard, kGuardBytes);
  }
  Arena arena() { return Arena(storage.data(), size); }
  bool guard_intact() const {
    for (std::size_t i = 0; i < kGuardBytes; ++i)
      if (storage[size + i] != kGuard) return false;
    return true;
  }
  std::vector<std::uint8_t> storage;
  std::size_t size;
};

// A synthetic RGB frame with texture (so that every channel is non-trivial).
std::vector<std::uint8_t> synthetic_rgb(int w, int h) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &px[(static_cast<std::size_t>(y) * w + x) * 3];
      p[0] = static_cast<std::uint8_t>((x * 7 + y * 3) & 0xff);
      p[1] = static_cast<std::uint8_t>((x * x + y * 5) & 0xff);
      p[2] = static_cast<std::uint8_t>(((x ^ y) * 11) & 0xff);
    }
  return px;
}

class ChannelsBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    guarded_ = std::make_unique<GuardedArena>(ChannelComputer::arena_bytes(cfg_, kMaxW, kMaxH));
    arena_ = guarded_->arena();
    ASSERT_EQ(chn_.init(cfg_, kMaxW, kMaxH, arena_), Status::kOk);
    rgb_ = synthetic_rgb(kMaxW, kMaxH);
  }
  ImageView view(int w, int h) const { return ImageView{rgb_.data(), w, h, kMaxW * 3, PixelFormat::kRgb8}; }

  static constexpr int kMaxW = 64, kMaxH = 48;
  ChannelConfig cfg_;
  std::unique_ptr<GuardedArena> guarded_;
  Arena arena_;
  ChannelComputer chn_;
  std::vector<std::uint8_t> rgb_;
};

TEST_F(ChannelsBadInput, InvalidViewsAreRejected) {
  ChannelPlanes out;
  ImageView v = view(kMaxW, kMaxH);
  v.data = nullptr;
  EXPECT_EQ(chn_.compute(v, &out), Status::kNullPointer);
  v = view(0, kMaxH);
  EXPECT_EQ(chn_.compute(v, &out), Status::kBadImageSize);
  v = view(kMaxW, -3);
  EXPECT_EQ(chn_.compute(v, &out), Status::kBadImageSize);
  v = view(kMaxW, kMaxH);
  v.stride = kMaxW * 3 - 1;
  EXPECT_EQ(chn_.compute(v, &out), Status::kBadStride);
  v = view(kMaxW, kMaxH);
  v.format = static_cast<PixelFormat>(99);
  EXPECT_EQ(chn_.compute(v, &out), Status::kBadPixelFormat);
  EXPECT_EQ(chn_.compute(view(kMaxW, kMaxH), nullptr), Status::kNullPointer);
  EXPECT_EQ(out.data, nullptr);  // untouched on error
  EXPECT_TRUE(guarded_->guard_intact());
}

TEST_F(ChannelsBadInput, FrameSizeBeyondInitOrBelowOneCellIsRejected) {
  std::vector<std::uint8_t> big = synthetic_rgb(kMaxW + 1, kMaxH);
  ChannelPlanes out;
  EXPECT_EQ(chn_.compute(ImageView{big.data(), kMaxW + 1, kMaxH, (kMaxW + 1) * 3, PixelFormat::kRgb8}, &out),
            Status::kFrameTooLarge);
  EXPECT_EQ(chn_.compute(view(3, kMaxH), &out), Status::kFrameTooSmall);
  // The largest and odd sizes work (cropped to multiples of shrink).
  ASSERT_EQ(chn_.compute(view(kMaxW, kMaxH), &out), Status::kOk);
  EXPECT_EQ(out.width, kMaxW / 4);
  ASSERT_EQ(chn_.compute(view(kMaxW - 1, 5), &out), Status::kOk);
  EXPECT_EQ(out.width, (kMaxW - 1) / 4);
  EXPECT_EQ(out.height, 1);
  EXPECT_TRUE(guarded_->guard_intact());
}

TEST(ChannelsInit, BadConfigAndArenaAreRejected) {
  ChannelComputer chn;
  ChannelPlanes out;
  std::uint8_t px[64 * 3] = {};
  EXPECT_EQ(chn.compute(ImageView{px, 8, 8, 24, PixelFormat::kRgb8}, &out), Status::kNotInitialised);
  ChannelConfig bad;
  bad.shrink = 0;
  EXPECT_EQ(ChannelComputer::arena_bytes(bad, 64, 48), 0u);
  std::vector<std::uint8_t> buf(ChannelComputer::arena_bytes(ChannelConfig{}, 64, 48));
  Arena a1(buf.data(), buf.size());
  EXPECT_EQ(chn.init(bad, 64, 48, a1), Status::kBadConfig);
  bad = ChannelConfig{};
  bad.orient_bins = -1;
  EXPECT_EQ(chn.init(bad, 64, 48, a1), Status::kBadConfig);
  bad = ChannelConfig{};
  bad.norm_const = 0;
  EXPECT_EQ(chn.init(bad, 64, 48, a1), Status::kBadConfig);
  bad = ChannelConfig{};
  bad.color = ColorMode::kNone;
  bad.grad_mag = false;
  bad.orient_bins = 0;
  EXPECT_EQ(chn.init(bad, 64, 48, a1), Status::kBadConfig);  // no channel at all
  bad = ChannelConfig{};
  bad.arithmetic = static_cast<Arithmetic>(7);  // neither reference nor portable
  EXPECT_EQ(chn.init(bad, 64, 48, a1), Status::kBadConfig);
  bad.arithmetic = Arithmetic::kPortable;
  EXPECT_EQ(chn.init(bad, 64, 48, a1), Status::kOk);
  EXPECT_EQ(chn.init(ChannelConfig{}, 0, 48, a1), Status::kBadImageSize);
  EXPECT_EQ(chn.init(ChannelConfig{}, 1 << 15, 8, a1), Status::kBadImageSize);  // side limit
  EXPECT_EQ(chn.init(ChannelConfig{}, 8000, 8000, a1), Status::kBadImageSize);  // pixel limit
  EXPECT_EQ(ChannelComputer::arena_bytes(ChannelConfig{}, 8000, 8000), 0u);
  EXPECT_EQ(Pyramid::arena_bytes(ChannelConfig{}, PyramidConfig{}, 100000, 100000), 0u);
  Arena measuring;
  EXPECT_EQ(chn.init(ChannelConfig{}, 64, 48, measuring), Status::kNullPointer);
  GuardedArena small(buf.size() / 2);
  Arena a2 = small.arena();
  EXPECT_EQ(chn.init(ChannelConfig{}, 64, 48, a2), Status::kArenaTooSmall);
  EXPECT_EQ(chn.compute(ImageView{px, 8, 8, 24, PixelFormat::kRgb8}, &out), Status::kNotInitialised);
  EXPECT_TRUE(small.guard_intact());
  Arena none(nullptr, 1000);  // no buffer: behaves as a measuring arena
  EXPECT_EQ(chn.init(ChannelConfig{}, 64, 48, none), Status::kNullPointer);
}

// Channels of a frame, copied out (the computer's output is overwritten by the next call).
std::vector<float> channels_of(ChannelComputer& chn, const ImageView& v) {
  ChannelPlanes out;
  EXPECT_EQ(chn.compute(v, &out), Status::kOk);
  std::vector<float> values;
  for (int k = 0; k < out.channels; ++k)
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x) values.push_back(out.at(k, y, x));
  return values;
}

TEST_F(ChannelsBadInput, PixelOrdersAndStridesGiveTheSameChannels) {
  const std::vector<float> ref = channels_of(chn_, view(kMaxW, kMaxH));
  const int n = kMaxW * kMaxH;
  std::vector<std::uint8_t> bgr(n * 3), rgba(n * 4), bgra(n * 4),
      padded(static_cast<std::size_t>(kMaxH) * (kMaxW * 3 + 13));
  for (int i = 0; i < n; ++i) {
    const std::uint8_t* p = &rgb_[i * 3];
    bgr[i * 3] = p[2], bgr[i * 3 + 1] = p[1], bgr[i * 3 + 2] = p[0];
    rgba[i * 4] = p[0], rgba[i * 4 + 1] = p[1], rgba[i * 4 + 2] = p[2], rgba[i * 4 + 3] = 7;
    bgra[i * 4] = p[2], bgra[i * 4 + 1] = p[1], bgra[i * 4 + 2] = p[0], bgra[i * 4 + 3] = 9;
  }
  for (int y = 0; y < kMaxH; ++y) std::memcpy(&padded[y * (kMaxW * 3 + 13)], &rgb_[y * kMaxW * 3], kMaxW * 3);
  EXPECT_EQ(channels_of(chn_, ImageView{bgr.data(), kMaxW, kMaxH, kMaxW * 3, PixelFormat::kBgr8}), ref);
  EXPECT_EQ(channels_of(chn_, ImageView{rgba.data(), kMaxW, kMaxH, kMaxW * 4, PixelFormat::kRgba8}), ref);
  EXPECT_EQ(channels_of(chn_, ImageView{bgra.data(), kMaxW, kMaxH, kMaxW * 4, PixelFormat::kBgra8}), ref);
  EXPECT_EQ(channels_of(chn_, ImageView{padded.data(), kMaxW, kMaxH, kMaxW * 3 + 13, PixelFormat::kRgb8}), ref);
}

TEST_F(ChannelsBadInput, GreyFramesFeedLuvAsEqualRgb) {
  const int n = kMaxW * kMaxH;
  std::vector<std::uint8_t> grey(n), rgb(n * 3);
  for (int i = 0; i < n; ++i) {
    grey[i] = rgb_[i * 3 + 1];
    rgb[i * 3] = rgb[i * 3 + 1] = rgb[i * 3 + 2] = grey[i];
  }
  EXPECT_EQ(channels_of(chn_, ImageView{grey.data(), kMaxW, kMaxH, kMaxW, PixelFormat::kGray8}),
            channels_of(chn_, ImageView{rgb.data(), kMaxW, kMaxH, kMaxW * 3, PixelFormat::kRgb8}));
}

TEST(PyramidBadInput, StatusesAndRecovery) {
  const ChannelConfig cc;
  const PyramidConfig pc;
  GuardedArena guarded(Pyramid::arena_bytes(cc, pc, 320, 240));
  Arena arena = guarded.arena();
  Pyramid pyr;
  std::vector<std::uint8_t> rgb = synthetic_rgb(321, 240);
  const ImageView ok{rgb.data(), 320, 240, 321 * 3, PixelFormat::kRgb8};
  EXPECT_EQ(pyr.compute(ok), Status::kNotInitialised);
  ASSERT_EQ(pyr.init(cc, pc, 320, 240, arena), Status::kOk);
  ImageView v = ok;
  v.data = nullptr;
  EXPECT_EQ(pyr.compute(v), Status::kNullPointer);
  v = ok;
  v.height = 0;
  EXPECT_EQ(pyr.compute(v), Status::kBadImageSize);
  v = ok;
  v.stride = 100;
  EXPECT_EQ(pyr.compute(v), Status::kBadStride);
  v = ok;
  v.width = 321;
  EXPECT_EQ(pyr.compute(v), Status::kFrameTooLarge);
  EXPECT_EQ(pyr.level_count(), 0);
  v = ok;
  v.height = 99;  // below the model's 100 rows
  EXPECT_EQ(pyr.compute(v), Status::kFrameTooSmall);
  EXPECT_EQ(pyr.level_count(), 0);
  ASSERT_EQ(pyr.compute(ok), Status::kOk);
  EXPECT_GT(pyr.level_count(), 1);
  // Odd sizes within the limit work and give levels of the rounded sizes.
  v = ok;
  v.width = 203;
  v.height = 157;
  ASSERT_EQ(pyr.compute(v), Status::kOk);
  for (int i = 0; i < pyr.level_count(); ++i) {  // round(size * scale / shrink) + padding
    const PyramidLevel& lvl = pyr.level(i);
    EXPECT_EQ(lvl.channels.height, static_cast<int>(std::lround(157 * double(lvl.scale) / 4)) + 2 * 4) << i;
    EXPECT_EQ(lvl.channels.width, static_cast<int>(std::lround(203 * double(lvl.scale) / 4)) + 2 * 3) << i;
  }
  EXPECT_TRUE(guarded.guard_intact());
  PyramidConfig bad = pc;
  bad.per_octave = 0;
  Pyramid other;
  Arena arena2 = guarded.arena();
  EXPECT_EQ(other.init(cc, bad, 320, 240, arena2), Status::kBadConfig);
  EXPECT_EQ(Pyramid::arena_bytes(cc, bad, 320, 240), 0u);
}

TEST(PyramidBadInput, MoreScalesThanLevelsIsRejected) {
  // 16 scales per octave: a 2048x2048 frame has 70 scales, more than kMaxLevels (64); the
  // pyramid used to keep the first 64 and report kOk.
  const ChannelConfig cc;
  PyramidConfig pc;
  pc.per_octave = 16;
  EXPECT_EQ(Pyramid::arena_bytes(cc, pc, 2048, 2048), 0u);
  std::vector<std::uint8_t> buf(4096);
  Arena arena(buf.data(), buf.size());
  Pyramid pyr;
  EXPECT_EQ(pyr.init(cc, pc, 2048, 2048, arena), Status::kBadConfig);
  // 1024x1024 has 54 scales: accepted.
  EXPECT_GT(Pyramid::arena_bytes(cc, pc, 1024, 1024), 0u);
}

TEST(PyramidBadInput, EveryFrameSizeUpToTheLimitFits) {
  // Frames of every shape within the init size: the level pool bound must hold them all.
  const ChannelConfig cc;
  const PyramidConfig pc;
  constexpr int kW = 180, kH = 140;
  GuardedArena guarded(Pyramid::arena_bytes(cc, pc, kW, kH));
  Arena arena = guarded.arena();
  Pyramid pyr;
  ASSERT_EQ(pyr.init(cc, pc, kW, kH, arena), Status::kOk);
  std::vector<std::uint8_t> rgb = synthetic_rgb(kW, kH);
  for (int h = 96; h <= kH; h += 3)
    for (int w = 36; w <= kW; w += 5) {
      const Status s = pyr.compute(ImageView{rgb.data(), w, h, kW * 3, PixelFormat::kRgb8});
      const bool big_enough = h >= 100 && w >= 41;
      ASSERT_EQ(s, big_enough ? Status::kOk : Status::kFrameTooSmall) << w << "x" << h;
    }
  EXPECT_TRUE(guarded.guard_intact());
}

TEST(PyramidChannelSets, EverySetComputesAndPadsByKind) {
  constexpr int kW = 160, kH = 120;
  std::vector<std::uint8_t> rgb = synthetic_rgb(kW, kH);
  const ImageView frame{rgb.data(), kW, kH, kW * 3, PixelFormat::kRgb8};
  PyramidConfig pc;
  pc.min_h = 32;
  pc.min_w = 32;
  ChannelConfig sets[3];
  sets[0].lbp = true;                // L U V M H0..H5 LBP
  sets[1].color = ColorMode::kGray;  // grey M H0..H5
  sets[2].color = ColorMode::kNone;  // M H0..H5 LBP
  sets[2].lbp = true;
  for (const ChannelConfig& cc : sets) {
    GuardedArena guarded(Pyramid::arena_bytes(cc, pc, kW, kH));
    Arena arena = guarded.arena();
    Pyramid pyr;
    ASSERT_EQ(pyr.init(cc, pc, kW, kH, arena), Status::kOk);
    ASSERT_EQ(pyr.compute(frame), Status::kOk);
    ASSERT_GT(pyr.level_count(), 8);
    const int pad_h = pc.pad_h / cc.shrink, pad_w = pc.pad_w / cc.shrink;
    for (int i = 0; i < pyr.level_count(); ++i) {
      const ConstChannelPlanes& p = pyr.level(i).channels;
      ASSERT_EQ(p.channels, cc.channel_count());
      for (int k = 0; k < p.channels; ++k) {
        const bool colour = channel_kind(cc, k) == ChannelKind::kColor;
        const int last_y = p.height - pad_h - 1, last_x = p.width - pad_w - 1;
        for (int y = 0; y < p.height; ++y)
          for (int x = 0; x < p.width; ++x) {
            const bool inside = y >= pad_h && y <= last_y && x >= pad_w && x <= last_x;
            const float v = p.at(k, y, x);
            ASSERT_TRUE(std::isfinite(v));
            if (inside) continue;
            // Colour replicates the nearest interior cell; every other kind is zero.
            const int ny = y < pad_h ? pad_h : y > last_y ? last_y : y;
            const int nx = x < pad_w ? pad_w : x > last_x ? last_x : x;
            ASSERT_EQ(v, colour ? p.at(k, ny, nx) : 0.0f) << i << " " << k << " " << y << "," << x;
          }
      }
    }
    EXPECT_TRUE(guarded.guard_intact());
  }
}

TEST(PyramidConfigs, OctaveUpAndAllExactLevels) {
  constexpr int kW = 130, kH = 110;
  std::vector<std::uint8_t> rgb = synthetic_rgb(kW, kH);
  const ImageView frame{rgb.data(), kW, kH, kW * 3, PixelFormat::kRgb8};
  const ChannelConfig cc;
  PyramidConfig up;
  up.octave_up = 1;  // scales 2 .. : exact at 2, 1, 1/2
  PyramidConfig exact;
  exact.approx = 0;  // every level computed
  for (const PyramidConfig& pc : {up, exact}) {
    GuardedArena guarded(Pyramid::arena_bytes(cc, pc, kW, kH));
    Arena arena = guarded.arena();
    Pyramid pyr;
    ASSERT_EQ(pyr.init(cc, pc, kW, kH, arena), Status::kOk);
    ASSERT_EQ(pyr.compute(frame), Status::kOk);
    const int expected = pyramid_nominal_scale_count(kH, kW, cc.shrink, pc);
    EXPECT_GE(pyr.level_count(), expected - 1);  // minus duplicates after nudging
    EXPECT_LE(pyr.level_count(), expected);
    const PyramidLevel& first = pyr.level(0);
    EXPECT_NEAR(first.scale, pc.octave_up == 1 ? 2.0f : 1.0f, 0.03f);
    EXPECT_EQ(first.channels.height, static_cast<int>(std::lround(kH * double(first.scale) / 4)) + 8);
    for (int i = 0; i < pyr.level_count(); ++i) {
      EXPECT_EQ(pyr.level(i).exact, pc.approx == 0 || i % (pc.approx + 1) == 0) << i;
      if (i > 0) {
        EXPECT_LT(pyr.level(i).scale, pyr.level(i - 1).scale);
      }
    }
    EXPECT_TRUE(guarded.guard_intact());
  }
}

}  // namespace
}  // namespace ubd
