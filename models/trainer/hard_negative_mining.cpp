#include "models/trainer/hard_negative_mining.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <opencv2/imgproc.hpp>

#include "engine/detect/detector.h"
#include "models/common/progress.h"
#include "models/eval/matching.h"
#include "models/format/detector_blob.h"
#include "models/trainer/detector_export.h"
#include "models/trainer/image_folder.h"
#include "models/trainer/parallel.h"
#include "models/trainer/training_windows.h"

namespace ubd::train {
namespace {

// Early models pass many windows on a busy image; the detector must hold them all before NMS.
constexpr int kMaxCandidates = 1 << 18;
// The pyramid rounds level sizes to multiples of shrink and can round a frame of exactly the
// maximum size up past it, which it then refuses.
constexpr int kSizeHeadroom = 8;
const double kPartUpscales[] = {1.0, 2.0, 3.0};

struct Mined {
  Detection detection;         // box in original image coordinates
  std::vector<float> features; // the runtime pyramid's window
};

// Per image: `select` picks from the detections (in original coordinates, all scans pooled,
// sorted by score) the indices of those to keep.
using Selector = std::vector<std::size_t> (*)(const cv::Mat& image, const std::vector<Mined>& found, int per_image);

// The window of a detection in the pyramid the Detector just computed: the level whose box
// size is the detection's, the cell where the Detector's box formula puts it.
bool window_features(const Detector& det, const Detection& d, int cells, std::vector<float>* out) {
  const auto& p = det.model().params();
  const Pyramid& pyr = det.pyramid();
  const double shift_w = (p.padded_w - p.model_w) / 2.0 - p.pad_w;
  const double shift_h = (p.padded_h - p.model_h) / 2.0 - p.pad_h;
  for (int li = 0; li < pyr.level_count(); ++li) {
    const PyramidLevel& level = pyr.level(li);
    const float box_w = static_cast<float>(p.model_w / static_cast<double>(level.scale));
    if (std::abs(box_w - d.box.w) > 1e-3f * box_w) continue;
    const int col = static_cast<int>(std::lround((d.box.x * level.scale_w - shift_w) / p.stride));
    const int row = static_cast<int>(std::lround((d.box.y * level.scale_h - shift_h) / p.stride));
    const ChannelPlanes& ch = level.channels;
    if (row < 0 || col < 0 || row + cells > ch.height || col + cells > ch.width) return false;
    out->resize(static_cast<std::size_t>(ch.channels) * cells * cells);
    float* o = out->data();
    for (int k = 0; k < ch.channels; ++k)
      for (int r = 0; r < cells; ++r)
        for (int c = 0; c < cells; ++c) *o++ = ch.at(k, row + r, col + c);
    return true;
  }
  return false;
}

bool mine(const std::vector<std::string>& images, int first, int count, const BoostedModel& model,
          const TrainerConfig& cfg, int per_image, const double* upscales, int n_upscales, Selector select,
          const char* label, std::vector<float>* features, int* mined, std::string* error) {
  const std::vector<std::uint8_t> blob = build_detector_blob(export_detector(model, cfg.channels, cfg.geometry), error);
  if (blob.empty()) return false;
  DetectorModel dm;
  if (dm.open(blob.data(), blob.size()) != Status::kOk) {
    *error = std::string("mining: exported blob rejected: ") + dm.error();
    return false;
  }
  std::vector<cv::Mat> decoded(static_cast<std::size_t>(count));
  int max_w = 1, max_h = 1;
  for (int i = 0; i < count; ++i) {
    if (!load_bgr(images[static_cast<std::size_t>(first + i)], &decoded[static_cast<std::size_t>(i)], error)) return false;
    const double up = *std::max_element(upscales, upscales + n_upscales);
    max_w = std::max(max_w, static_cast<int>(decoded[static_cast<std::size_t>(i)].cols * up + 1));
    max_h = std::max(max_h, static_cast<int>(decoded[static_cast<std::size_t>(i)].rows * up + 1));
  }
  max_w += kSizeHeadroom, max_h += kSizeHeadroom;
  const int cells = cfg.geometry.window_cells();

  std::vector<std::vector<Mined>> kept(static_cast<std::size_t>(count));
  std::mutex m;
  bool failed = false;
  Progress progress(label, static_cast<std::size_t>(count));
  parallel_for(cfg.threads, static_cast<std::size_t>(count), [&](std::size_t b, std::size_t e, int) {
    DetectorLimits limits;
    limits.max_candidates = kMaxCandidates;
    std::vector<std::uint8_t> arena(Detector::arena_bytes(dm, max_w, max_h, limits));
    Detector det;
    Status s = det.init(dm, max_w, max_h, arena.data(), arena.size(), limits);
    bool lost = false;
    for (std::size_t i = b; i < e && s == Status::kOk && !failed && !lost; ++i) {
      std::vector<Mined> found;
      for (int u = 0; u < n_upscales && s == Status::kOk; ++u) {
        cv::Mat img = decoded[i];
        if (upscales[u] != 1.0) cv::resize(img, img, cv::Size(), upscales[u], upscales[u], cv::INTER_LINEAR);
        const ImageView view{img.data, img.cols, img.rows, static_cast<std::ptrdiff_t>(img.step[0]), PixelFormat::kBgr8};
        Detections d;
        s = det.detect(view, &d);
        if (s == Status::kFrameTooSmall) {
          s = Status::kOk;
          continue;
        }
        for (int k = 0; s == Status::kOk && k < d.count; ++k) {
          Mined x;
          if (!window_features(det, d.items[k], cells, &x.features)) {
            lost = true;  // cannot happen with the Detector's own boxes; reported below
            break;
          }
          const float inv = static_cast<float>(1.0 / upscales[u]);
          const Box& bx = d.items[k].box;
          x.detection = Detection{Box{bx.x * inv, bx.y * inv, bx.w * inv, bx.h * inv}, d.items[k].score};
          found.push_back(std::move(x));
        }
      }
      if (s != Status::kOk || lost) break;
      std::stable_sort(found.begin(), found.end(),
                       [](const Mined& a, const Mined& c) { return a.detection.score > c.detection.score; });
      for (std::size_t k : select(decoded[i], found, per_image)) kept[i].push_back(std::move(found[k]));
      progress.tick();
    }
    if (s != Status::kOk || lost) {
      std::lock_guard<std::mutex> lock(m);
      failed = true;
      *error = lost ? std::string("mining: a detection matches no pyramid window")
                    : std::string("mining: detector failed: ") + status_message(s);
    }
  });
  progress.done();
  if (failed) return false;
  *mined = 0;
  for (const auto& per : kept)
    for (const auto& x : per) {
      features->insert(features->end(), x.features.begin(), x.features.end());
      ++*mined;
    }
  return true;
}

std::vector<std::size_t> best_of_image(const cv::Mat&, const std::vector<Mined>& found, int per_image) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < found.size() && static_cast<int>(k) < per_image; ++k) out.push_back(k);
  return out;
}

std::vector<std::size_t> wrong_part_of_person(const cv::Mat& image, const std::vector<Mined>& found, int per_image) {
  const Box truth = inria_upper_body(image.cols, image.rows);
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < found.size() && static_cast<int>(out.size()) < per_image; ++k)
    if (eval::intersection_over_union(found[k].detection.box, truth) <= kPartMaxIou) out.push_back(k);
  return out;
}

}  // namespace

bool mine_negative_images(const std::vector<std::string>& images, int first, int count, const BoostedModel& model,
                          const TrainerConfig& cfg, int per_image, std::vector<float>* features, int* mined,
                          std::string* error) {
  const double one = 1.0;
  return mine(images, first, count, model, cfg, per_image, &one, 1, best_of_image, "  mining false positives",
              features, mined, error);
}

bool mine_person_parts(const std::vector<std::string>& images, int first, int count, const BoostedModel& model,
                       const TrainerConfig& cfg, int per_image, std::vector<float>* features, int* mined,
                       std::string* error) {
  return mine(images, first, count, model, cfg, per_image, kPartUpscales,
              static_cast<int>(sizeof kPartUpscales / sizeof kPartUpscales[0]), wrong_part_of_person,
              "  mining person parts", features, mined, error);
}

}  // namespace ubd::train
