#include "models/trainer/window_features.h"

#include <algorithm>

#include "platform/arena.h"

namespace ubd::train {

WindowFeatures::Level* WindowFeatures::level_for(int h, int w, std::string* error) {
  for (auto& l : levels_)
    if (l->h == h && l->w == w) return l.get();
  // One exact level: no padding, and the smallest level is the crop itself.
  PyramidConfig p = pyramid_config_;
  p.octave_up = 0;
  p.pad_h = p.pad_w = 0;
  p.min_h = h, p.min_w = w;
  auto l = std::make_unique<Level>();
  l->h = h, l->w = w;
  l->arena.assign(Pyramid::arena_bytes(channels_, p, w, h), 0);
  Arena arena(l->arena.data(), l->arena.size());
  const Status s = l->pyramid.init(channels_, p, w, h, arena);
  if (s != Status::kOk) {
    *error = std::string("window features: pyramid init failed: ") + status_message(s);
    return nullptr;
  }
  levels_.push_back(std::move(l));
  return levels_.back().get();
}

bool WindowFeatures::init(const ChannelConfig& channels, const PyramidConfig& pyramid, const WindowGeometry& g,
                          std::string* error) {
  channels_ = channels;
  pyramid_config_ = pyramid;
  g_ = g;
  levels_.clear();
  return level_for(g.crop_h(), g.crop_w(), error) != nullptr;
}

bool WindowFeatures::run(Level* l, const cv::Mat& crop, std::string* error) {
  const ImageView view{crop.data, crop.cols, crop.rows, static_cast<std::ptrdiff_t>(crop.step[0]), PixelFormat::kBgr8};
  const Status s = l->pyramid.compute(view);
  if (s != Status::kOk || l->pyramid.level_count() < 1) {
    *error = std::string("window features: pyramid failed: ") + status_message(s);
    return false;
  }
  return true;
}

bool WindowFeatures::compute(const cv::Mat& crop, float* out, std::string* error) {
  return compute_cut(crop, 0, 0, out, error);
}

bool WindowFeatures::compute_cut(const cv::Mat& crop, int cut_bottom, int cut_right, float* out, std::string* error) {
  if (crop.type() != CV_8UC3 || crop.cols != g_.crop_w() || crop.rows != g_.crop_h() || !crop.isContinuous()) {
    *error = "window features: crop must be a continuous 8-bit BGR image of the crop size";
    return false;
  }
  const int cells_h = g_.cells_h(), cells_w = g_.cells_w(), m = g_.margin_cells;
  if (cut_bottom < 0 || cut_right < 0 || cut_bottom >= cells_h || cut_right >= cells_w) {
    *error = "window features: the edge cut must leave at least one cell of the window";
    return false;
  }
  const int keep_h = cells_h - cut_bottom, keep_w = cells_w - cut_right;  // window cells inside the frame
  const int rows = cut_bottom ? (m + keep_h) * g_.shrink : crop.rows;
  const int cols = cut_right ? (m + keep_w) * g_.shrink : crop.cols;
  Level* l = level_for(rows, cols, error);
  if (!l) return false;
  if (!run(l, rows == crop.rows && cols == crop.cols ? crop : crop(cv::Rect(0, 0, cols, rows)), error)) return false;
  const ConstChannelPlanes& ch = l->pyramid.level(0).channels;
  if (ch.width < m + keep_w + (cut_right ? 0 : m) || ch.height < m + keep_h + (cut_bottom ? 0 : m) ||
      ch.channels != channels_.channel_count()) {
    *error = "window features: unexpected channel plane size";
    return false;
  }
  float* o = out;
  for (int k = 0; k < ch.channels; ++k) {
    const bool replicate = channel_kind(channels_, k) == ChannelKind::kColor;
    for (int r = 0; r < cells_h; ++r)
      for (int c = 0; c < cells_w; ++c) {
        const bool outside = r >= keep_h || c >= keep_w;
        *o++ = !outside    ? ch.at(k, r + m, c + m)
               : replicate ? ch.at(k, std::min(r, keep_h - 1) + m, std::min(c, keep_w - 1) + m)
                           : 0.f;
      }
  }
  return true;
}

}  // namespace ubd::train
