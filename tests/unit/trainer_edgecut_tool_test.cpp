// Edge-cut positives (--edge-cut): a window cut by the frame's bottom or side edge gets, in
// the cut cells, exactly the values the detector's pyramid pads a frame with (colour
// replicated from the last row/column inside, every other channel 0), and inside it the
// values of the frame's own level (its border effects included).
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgcodecs.hpp>

#include "engine/channels/pyramid.h"
#include "models/trainer/trainer_config.h"
#include "models/trainer/training_windows.h"
#include "models/trainer/window_crop.h"
#include "models/trainer/window_features.h"
#include "models/trainer/window_jobs.h"
#include "tests/support/temp_path.h"
#include "platform/arena.h"

namespace ubd::train {
namespace {

cv::Mat smooth_noise(int w, int h, std::uint64_t seed) {
  cv::Mat img(h, w, CV_8UC3);
  std::mt19937_64 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int base = (x * 3 + y * 2) % 200;
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(base + rng() % 40), static_cast<uchar>(rng() % 256),
                                          static_cast<uchar>((x * y) % 256));
    }
  return img;
}

// Compares the cut window's features with the pyramid of the frame `frame_rect` of `image`,
// the window's padded top-left at (wx, wy) in frame pixels.
void expect_pyramid_values(const cv::Mat& image, const cv::Rect& frame_rect, int wx, int wy, int cut_bottom,
                           int cut_right) {
  ChannelConfig ch;
  ASSERT_TRUE(variant_channels('c', &ch));  // LUV, M, H, LBP: every channel kind
  const WindowGeometry g;
  const PyramidConfig pc = detector_pyramid(g);

  // The frame's level at scale 1, as the detector computes it.
  const cv::Mat frame = image(frame_rect).clone();
  std::vector<std::uint8_t> buf(Pyramid::arena_bytes(ch, pc, frame.cols, frame.rows));
  Arena arena(buf.data(), buf.size());
  Pyramid pyr;
  ASSERT_EQ(pyr.init(ch, pc, frame.cols, frame.rows, arena), Status::kOk);
  ASSERT_EQ(pyr.compute(ImageView{frame.data, frame.cols, frame.rows, static_cast<std::ptrdiff_t>(frame.step[0]),
                                  PixelFormat::kBgr8}),
            Status::kOk);
  const PyramidLevel& level = pyr.level(0);
  ASSERT_TRUE(level.exact);
  ASSERT_EQ(level.scale_h, 1.0f);
  ASSERT_EQ(level.scale_w, 1.0f);

  // The training window: cut from the uncut image (pixels beyond the frame exist there).
  const Box object{static_cast<float>(frame_rect.x + wx + g.pad_w()), static_cast<float>(frame_rect.y + wy + g.pad_h()),
                   static_cast<float>(g.object_w), static_cast<float>(g.object_h)};
  const cv::Mat crop = cut_window(image, object, g);
  WindowFeatures wf;
  std::string err;
  ASSERT_TRUE(wf.init(ch, pc, g, &err)) << err;
  std::vector<float> f(static_cast<std::size_t>(wf.feature_count()));
  ASSERT_TRUE(wf.compute_cut(crop, cut_bottom, cut_right, f.data(), &err)) << err;

  const int cells_h = g.cells_h(), cells_w = g.cells_w();
  const int r0 = (wy + pc.pad_h) / g.shrink, c0 = (wx + pc.pad_w) / g.shrink;  // the window in the padded level
  ASSERT_LE(r0 + g.cells_h(), level.channels.height) << "the detector never scans this window";
  ASSERT_LE(c0 + g.cells_w(), level.channels.width) << "the detector never scans this window";
  int padded_cells = 0;
  for (int k = 0; k < ch.channel_count(); ++k)
    for (int r = 0; r < cells_h; ++r)
      for (int c = 0; c < cells_w; ++c) {
        const float mine = f[static_cast<std::size_t>((k * cells_h + r) * cells_w + c)];
        const float theirs = level.channels.at(k, r0 + r, c0 + c);
        if (r >= cells_h - cut_bottom || c >= cells_w - cut_right) {
          // The frame's padding: exactly.
          ++padded_cells;
          if (channel_kind(ch, k) != ChannelKind::kColor) {
            EXPECT_EQ(theirs, 0.f);
            EXPECT_EQ(mine, 0.f) << "channel " << k << " cell " << r << "," << c;
          } else {
            EXPECT_NEAR(mine, theirs, 1e-6f) << "channel " << k << " cell " << r << "," << c;
          }
        } else if (r >= 1 && c >= 1 && (r < cells_h - 1 || cut_bottom) && (c < cells_w - 1 || cut_right)) {
          // Inside, away from the crop's own borders (the window's outermost cells see the
          // crop's margin through the smoothing), but up to the cut: there the crop ends
          // where the frame does, with the same border gradients and smoothing.
          EXPECT_NEAR(mine, theirs, 1e-5f) << "channel " << k << " cell " << r << "," << c;
        }
      }
  EXPECT_EQ(padded_cells, ch.channel_count() * (cells_h * cells_w - (cells_h - cut_bottom) * (cells_w - cut_right)));
}

TEST(EdgeCut, BottomCutCellsEqualThePyramidPadding) {
  const cv::Mat image = smooth_noise(200, 180, 1);
  // Frame rows 0..132; the window's padded rows 80..144 overhang it by 12 px = 3 cells, as
  // far as the detector's 12 px padding lets a window reach.
  expect_pyramid_values(image, cv::Rect(0, 0, 200, 132), 48, 80, 3, 0);
  // A one-cell cut.
  expect_pyramid_values(image, cv::Rect(0, 0, 200, 140), 48, 80, 1, 0);
}

TEST(EdgeCut, SideCutCellsEqualThePyramidPadding) {
  const cv::Mat image = smooth_noise(200, 180, 2);
  // Frame columns 0..120; the window's padded columns 64..128 overhang it by 8 px = 2 cells.
  expect_pyramid_values(image, cv::Rect(0, 0, 120, 180), 64, 40, 0, 2);
  // Both at once (a frame corner), 3 cells each.
  expect_pyramid_values(image, cv::Rect(0, 0, 116, 132), 64, 80, 3, 3);
}

TEST(EdgeCut, JobsFollowTheCutDistribution) {
  const WindowGeometry g;
  const std::vector<WindowJob> pos(3000, WindowJob{0, Box{10.f, 10.f, 40.f, 40.f}, 0.0, false});
  // The cut copies appended after the originals, which stay as they were.
  auto copies = [&](double fraction, const EdgeCutCells& cells) {
    std::vector<WindowJob> jobs = pos;
    add_edge_cut_copies(&jobs, fraction, cells, g, 1);
    for (std::size_t i = 0; i < pos.size(); ++i) EXPECT_EQ(jobs[i].cut_bottom + jobs[i].cut_right, 0);
    return std::vector<WindowJob>(jobs.begin() + static_cast<std::ptrdiff_t>(pos.size()), jobs.end());
  };
  const std::vector<WindowJob> cut = copies(0.3, EdgeCutCells{});
  EXPECT_NEAR(static_cast<double>(cut.size()) / pos.size(), 0.3, 0.04);
  int bottom = 0;
  for (const WindowJob& j : cut) {
    EXPECT_TRUE((j.cut_bottom > 0) != (j.cut_right > 0));
    EXPECT_LE(j.cut_bottom, 3);  // the frame padding, 12 px
    EXPECT_LE(j.cut_right, 3);
    bottom += j.cut_bottom > 0;
  }
  EXPECT_NEAR(static_cast<double>(bottom) / cut.size(), 2.0 / 3.0, 0.06);
  EXPECT_TRUE(copies(0.0, EdgeCutCells{}).empty());
  // Same seed, same cuts.
  const std::vector<WindowJob> again = copies(0.3, EdgeCutCells{});
  ASSERT_EQ(again.size(), cut.size());
  for (std::size_t i = 0; i < cut.size(); ++i) EXPECT_EQ(again[i].cut_bottom, cut[i].cut_bottom);
  // Wider caps reach further.
  int deep = 0;
  for (const WindowJob& j : copies(0.3, EdgeCutCells{6, 4})) {
    EXPECT_LE(j.cut_bottom, 6);
    EXPECT_LE(j.cut_right, 4);
    deep += j.cut_bottom > 3 || j.cut_right > 3;
  }
  EXPECT_GT(deep, 0);
}

// A window job whose frame ends at a row (WindowJob::frame_rows, the frame-cut crops of
// person-part mining) is described exactly as the same window in an image cut at that row.
TEST(FrameCut, JobOnACutFrameEqualsTheWindowInTheCutImage) {
  const cv::Mat image = smooth_noise(120, 200, 5);
  const std::string whole = test::temp_path("frame_cut_whole.png");
  const std::string cut = test::temp_path("frame_cut_rows.png");
  ASSERT_TRUE(cv::imwrite(whole, image));
  ASSERT_TRUE(cv::imwrite(cut, image.rowRange(0, 130).clone()));
  ChannelConfig ch;
  ASSERT_TRUE(variant_channels('c', &ch));  // LUV, M, H, LBP: every channel kind
  const WindowGeometry g = window_geometry(WindowShape::kHalfBody);
  const FeatureSetup setup{ch, detector_pyramid(g), g};
  // Object rows 70..118: the padded window reaches row 130, the frame's last 8 rows below
  // the cut, or 12 rows at 2x scale (object 96 px high).
  std::vector<WindowJob> on_whole, on_cut;
  for (const Box& object : {Box{30.f, 70.f, 40.f, 48.f}, Box{10.f, 40.f, 80.f, 96.f}, Box{20.f, 20.f, 40.f, 48.f}}) {
    WindowJob j{0, object, 0.0, false};
    on_whole.push_back(j);
    j.frame_rows = 130;
    on_whole.push_back(j);
    j.mirror = true;
    on_whole.push_back(j);
    on_cut.push_back(WindowJob{0, object, 0.0, false});
    on_cut.push_back(WindowJob{0, object, 0.0, false});
    on_cut.push_back(WindowJob{0, object, 0.0, true});
  }
  std::vector<float> a, b;
  std::string err;
  ASSERT_TRUE(compute_window_features(std::vector<std::string>{whole}, on_whole, setup, 2, "whole", &a, &err)) << err;
  ASSERT_TRUE(compute_window_features(std::vector<std::string>{cut}, on_cut, setup, 2, "cut", &b, &err)) << err;
  const std::size_t nf = static_cast<std::size_t>(window_feature_count(setup));
  ASSERT_EQ(a.size(), 9 * nf);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t j = 1; j < 9; ++j)
    if (j % 3)
      EXPECT_EQ(std::vector<float>(a.begin() + j * nf, a.begin() + (j + 1) * nf),
                std::vector<float>(b.begin() + j * nf, b.begin() + (j + 1) * nf))
          << "job " << j;
  // The cut reaches the first two windows (they differ from their uncut selves), not the third.
  auto job = [&](std::size_t j) { return std::vector<float>(a.begin() + j * nf, a.begin() + (j + 1) * nf); };
  EXPECT_NE(job(0), job(1));
  EXPECT_NE(job(3), job(4));
  EXPECT_EQ(job(6), job(7));
}

TEST(FrameCut, RowsBetweenTheWaistAndBelowItSeededPerImage) {
  // INRIA-convention objects of a 96 px person whose head top is row 32: half body 48 px
  // high, upper-body square 39.36 px.
  const std::vector<Box> half(200, Box{28.f, 32.f, 40.f, 48.f}), upper(200, Box{28.f, 32.f, 39.36f, 39.36f});
  for (WindowShape shape : {WindowShape::kHalfBody, WindowShape::kUpperBody}) {
    const std::vector<int> rows = frame_cut_rows(shape == WindowShape::kHalfBody ? half : upper, shape, 1);
    ASSERT_EQ(rows.size(), 200u);
    int lowest = 1 << 30, highest = 0;
    for (int r : rows) lowest = std::min(lowest, r), highest = std::max(highest, r);
    EXPECT_GE(lowest, 80);   // ceil(32 + 0.5 x 96): the waist
    EXPECT_LE(highest, 95);  // ceil(32 + 0.65 x 96)
    EXPECT_LE(lowest, 82);   // spread over the range
    EXPECT_GE(highest, 93);
    EXPECT_EQ(rows, frame_cut_rows(shape == WindowShape::kHalfBody ? half : upper, shape, 1));
    EXPECT_NE(rows, frame_cut_rows(shape == WindowShape::kHalfBody ? half : upper, shape, 2));
  }
  EXPECT_EQ(frame_cut_rows({Box{}}, WindowShape::kHalfBody, 1), std::vector<int>{0}) << "no object box, no cut";
}

TEST(EdgeCut, RefusesACutLeavingNoWindow) {
  ChannelConfig ch;
  ASSERT_TRUE(variant_channels('b', &ch));
  const WindowGeometry g;
  WindowFeatures wf;
  std::string err;
  ASSERT_TRUE(wf.init(ch, detector_pyramid(g), g, &err)) << err;
  const cv::Mat crop = smooth_noise(g.crop_w(), g.crop_h(), 3);
  std::vector<float> f(static_cast<std::size_t>(wf.feature_count()));
  EXPECT_FALSE(wf.compute_cut(crop, g.cells_h(), 0, f.data(), &err));
  EXPECT_NE(err.find("at least one cell"), std::string::npos) << err;
}

}  // namespace
}  // namespace ubd::train
