#include "models/trainer/window_scanner.h"

#include <algorithm>

#include "platform/arena.h"

namespace ubd::train {

bool WindowScanner::init(const ChannelConfig& channels, const PyramidConfig& pyramid, const WindowGeometry& g,
                         int max_width, int max_height, std::string* error) {
  channels_ = channels;
  pyramid_config_ = pyramid;
  geometry_ = g;
  arena_.assign(Pyramid::arena_bytes(channels, pyramid, max_width, max_height), 0);
  Arena arena(arena_.data(), arena_.size());
  const Status s = pyramid_.init(channels, pyramid, max_width, max_height, arena);
  if (s != Status::kOk) {
    *error = std::string("scanner: pyramid init failed: ") + status_message(s);
    return false;
  }
  return true;
}

bool WindowScanner::scan(const cv::Mat& bgr, const BoostedModel& model, std::vector<Detection>* out,
                         std::string* error) {
  out->clear();
  const ImageView view{bgr.data, bgr.cols, bgr.rows, static_cast<std::ptrdiff_t>(bgr.step[0]), PixelFormat::kBgr8};
  const Status s = pyramid_.compute(view);
  if (s == Status::kFrameTooSmall) return true;  // nothing fits: no windows
  if (s != Status::kOk) {
    *error = std::string("scanner: pyramid failed: ") + status_message(s);
    return false;
  }
  const int cells = geometry_.window_cells();
  const int shrink = channels_.shrink;
  const float shift_w = static_cast<float>(geometry_.pad() - pyramid_config_.pad_w);
  const float shift_h = static_cast<float>(geometry_.pad() - pyramid_config_.pad_h);
  const std::size_t nodes = model.trees.size() * 3;
  std::vector<std::ptrdiff_t> offset(nodes);
  for (int li = 0; li < pyramid_.level_count(); ++li) {
    const PyramidLevel& level = pyramid_.level(li);
    const ChannelPlanes& ch = level.channels;
    if (ch.width < cells || ch.height < cells) continue;
    for (std::size_t t = 0; t < model.trees.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int f = model.trees[t].feature[k];
        const int c = f / (cells * cells), r = (f / cells) % cells, x = f % cells;
        offset[t * 3 + k] = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(c) * ch.channel_stride) +
                            static_cast<std::ptrdiff_t>(r) * ch.row_stride + x;
      }
    for (int wr = 0; wr + cells <= ch.height; ++wr) {
      for (int wc = 0; wc + cells <= ch.width; ++wc) {
        const float* base = ch.data + static_cast<std::ptrdiff_t>(wr) * ch.row_stride + wc;
        float h = 0;
        bool rejected = false;
        for (std::size_t t = 0; t < model.trees.size(); ++t) {
          const Depth2Tree& tree = model.trees[t];
          const std::ptrdiff_t* o = &offset[t * 3];
          const bool left = base[o[0]] < tree.threshold[0];
          const int sidx = left ? 1 : 2;
          const int leaf = (left ? 0 : 2) + (base[o[sidx]] < tree.threshold[sidx] ? 0 : 1);
          h += tree.leaf[leaf];
          if (h <= model.stage_threshold) {
            rejected = true;
            break;
          }
        }
        if (rejected) continue;
        Detection d;
        d.box.x = (static_cast<float>(wc * shrink) + shift_w) / level.scale_w;
        d.box.y = (static_cast<float>(wr * shrink) + shift_h) / level.scale_h;
        d.box.w = static_cast<float>(geometry_.object) / level.scale_w;
        d.box.h = static_cast<float>(geometry_.object) / level.scale_h;
        d.score = h;
        out->push_back(d);
      }
    }
  }
  return true;
}

std::vector<Detection> greedy_nms_min(std::vector<Detection> boxes, float overlap) {
  std::stable_sort(boxes.begin(), boxes.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<Detection> kept;
  for (const auto& d : boxes) {
    bool suppressed = false;
    for (const auto& k : kept) {
      const float iw = std::min(d.box.x + d.box.w, k.box.x + k.box.w) - std::max(d.box.x, k.box.x);
      const float ih = std::min(d.box.y + d.box.h, k.box.y + k.box.h) - std::max(d.box.y, k.box.y);
      if (iw <= 0 || ih <= 0) continue;
      const float smaller = std::min(d.box.w * d.box.h, k.box.w * k.box.h);
      if (iw * ih / smaller > overlap) {
        suppressed = true;
        break;
      }
    }
    if (!suppressed) kept.push_back(d);
  }
  return kept;
}

}  // namespace ubd::train
