#include "models/trainer/hard_negative_mining.h"

#include <algorithm>
#include <functional>
#include <mutex>

#include <opencv2/imgproc.hpp>

#include "engine/detect/detector.h"
#include "engine/cli/progress.h"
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

// A detection in original image coordinates; `mirrored` when it was found on the mirror image
// (the box is then mapped back, and the window is cut from the original and flipped).
struct Candidate {
  Box box;
  float score = 0;
  bool mirrored = false;
};

// Per image: `select` turns the candidates (all scans pooled, sorted by score) into the windows
// to keep.
using Selector = std::function<std::vector<Candidate>(std::size_t i, std::vector<Candidate> found, int per_image)>;

// The scans of one image: each upscale, and each of those mirrored too when `mirror`.
struct ScanPlan {
  const double* upscales;
  int n_upscales;
  bool mirror;
  // Per image (indexed like `count`): > 0 scans only its rows above this one, the frame cut
  // there (WindowJob::frame_rows); nullptr = whole images.
  const std::vector<int>* frame_rows = nullptr;
};

bool mine(const std::vector<std::string>& images, int first, int count, const BoostedModel& model,
          const TrainerConfig& cfg, int per_image, const ScanPlan& plan, const Selector& select, const char* label,
          std::vector<WindowJob>* jobs, std::string* error) {
  const double* upscales = plan.upscales;
  const int n_upscales = plan.n_upscales;
  BoostedModel lenient = model;
  lenient.stage_thresholds.resize(model.trees.size(), model.stage_threshold(model.trees.size()));
  for (std::size_t t = 0; t < model.trees.size(); ++t)
    lenient.stage_thresholds[t] = model.stage_threshold(t) - cfg.mining_margin;
  const std::vector<std::uint8_t> blob = build_detector_blob(export_detector(lenient, cfg.channels, cfg.geometry),
                                                             error);
  if (blob.empty()) return false;
  DetectorModel dm;
  if (dm.open(blob.data(), blob.size()) != Status::kOk) {
    *error = std::string("mining: exported blob rejected: ") + dm.error();
    return false;
  }
  std::vector<cv::Mat> decoded(static_cast<std::size_t>(count));
  int max_w = 1, max_h = 1;
  for (int i = 0; i < count; ++i) {
    cv::Mat& image = decoded[static_cast<std::size_t>(i)];
    if (!load_bgr(images[static_cast<std::size_t>(first + i)], &image, error)) return false;
    const int rows = plan.frame_rows ? (*plan.frame_rows)[static_cast<std::size_t>(i)] : 0;
    if (rows > 0 && rows < image.rows) image = image.rowRange(0, rows).clone();
    const double up = *std::max_element(upscales, upscales + n_upscales);
    max_w = std::max(max_w, static_cast<int>(decoded[static_cast<std::size_t>(i)].cols * up + 1));
    max_h = std::max(max_h, static_cast<int>(decoded[static_cast<std::size_t>(i)].rows * up + 1));
  }
  max_w += kSizeHeadroom, max_h += kSizeHeadroom;

  std::vector<std::vector<Candidate>> kept(static_cast<std::size_t>(count));
  std::mutex m;
  bool failed = false;
  Progress progress(label, static_cast<std::size_t>(count));
  parallel_for(cfg.threads, static_cast<std::size_t>(count), [&](std::size_t b, std::size_t e, int) {
    DetectorLimits limits;
    limits.max_candidates = kMaxCandidates;
    std::vector<std::uint8_t> arena(Detector::arena_bytes(dm, max_w, max_h, limits));
    Detector det;
    Status s = det.init(dm, max_w, max_h, arena.data(), arena.size(), limits);
    for (std::size_t i = b; i < e && s == Status::kOk && !failed; ++i) {
      std::vector<Candidate> found;
      for (int u = 0; u < n_upscales && s == Status::kOk; ++u) {
        cv::Mat scaled = decoded[i];
        if (upscales[u] != 1.0) cv::resize(scaled, scaled, cv::Size(), upscales[u], upscales[u], cv::INTER_LINEAR);
        for (int m = 0; m < (plan.mirror ? 2 : 1) && s == Status::kOk; ++m) {
          cv::Mat img = scaled;
          if (m) cv::flip(scaled, img, 1);
          const ImageView view{img.data, img.cols, img.rows, static_cast<std::ptrdiff_t>(img.step[0]),
                               PixelFormat::kBgr8};
          Detections d;
          s = det.detect(view, &d);
          if (s == Status::kFrameTooSmall) {
            s = Status::kOk;
            continue;
          }
          const float inv = static_cast<float>(1.0 / upscales[u]);
          for (int k = 0; s == Status::kOk && k < d.count; ++k) {
            Box b = d.items[k].box;
            if (m) b.x = static_cast<float>(img.cols) - b.x - b.w;  // back to the unflipped image
            found.push_back(Candidate{Box{b.x * inv, b.y * inv, b.w * inv, b.h * inv}, d.items[k].score, m == 1});
          }
        }
      }
      if (s != Status::kOk) break;
      std::stable_sort(found.begin(), found.end(),
                       [](const Candidate& a, const Candidate& c) { return a.score > c.score; });
      kept[i] = select(i, std::move(found), per_image);
      progress.tick();
    }
    if (s != Status::kOk) {
      std::lock_guard<std::mutex> lock(m);
      failed = true, *error = std::string("mining: detector failed: ") + status_message(s);
    }
  });
  progress.done();
  if (failed) return false;
  for (int i = 0; i < count; ++i)
    for (const Candidate& c : kept[static_cast<std::size_t>(i)])
      jobs->push_back(WindowJob{first + i, c.box, 0.0, c.mirrored, 0, 0,
                                plan.frame_rows ? (*plan.frame_rows)[static_cast<std::size_t>(i)] : 0});
  return true;
}

std::vector<Candidate> best_of_image(std::size_t, std::vector<Candidate> found, int per_image) {
  if (static_cast<int>(found.size()) > per_image) found.resize(static_cast<std::size_t>(per_image));
  return found;
}

}  // namespace

bool mine_negative_images(const std::vector<std::string>& images, int first, int count, const BoostedModel& model,
                          const TrainerConfig& cfg, int per_image, std::vector<WindowJob>* jobs, std::string* error) {
  const ScanPlan plan{cfg.negative_upscales.data(), static_cast<int>(cfg.negative_upscales.size()),
                      cfg.mirror_negative_images};
  return mine(images, first, count, model, cfg, per_image, plan, best_of_image, "  mining false positives", jobs,
              error);
}

bool mine_street_images(const std::vector<std::string>& images, int first, const StreetMasks& masks,
                        const BoostedModel& model, const TrainerConfig& cfg, int per_image,
                        std::vector<WindowJob>* jobs, std::string* error) {
  const double one = 1.0;
  const WindowGeometry& g = cfg.geometry;
  auto clear_of_people = [&](std::size_t i, std::vector<Candidate> found, int n) {
    std::vector<Candidate> out;
    for (const auto& d : found) {
      if (!masks.clear(i, padded_window(d.box, g))) continue;
      out.push_back(d);
      if (static_cast<int>(out.size()) >= n) break;
    }
    return out;
  };
  return mine(images, first, static_cast<int>(masks.size()), model, cfg, per_image, ScanPlan{&one, 1, false},
              clear_of_people, "  mining street false positives", jobs, error);
}

bool mine_person_parts(const std::vector<std::string>& images, int first, const std::vector<Box>& truth,
                       const BoostedModel& model, const TrainerConfig& cfg, int per_image, std::vector<WindowJob>* jobs,
                       std::string* error, double max_iou, const std::vector<int>* frame_rows) {
  const int count = static_cast<int>(truth.size());
  auto wrong_part_of_person = [&](std::size_t i, std::vector<Candidate> found, int n) {
    std::vector<Candidate> out;
    for (const auto& d : found) {
      if (eval::intersection_over_union(d.box, truth[i]) >= max_iou) continue;
      out.push_back(d);
      if (static_cast<int>(out.size()) >= n) break;
    }
    return out;
  };
  const ScanPlan plan{kPartUpscales, static_cast<int>(sizeof kPartUpscales / sizeof kPartUpscales[0]), false,
                      frame_rows};
  return mine(images, first, count, model, cfg, per_image, plan, wrong_part_of_person,
              frame_rows ? "  mining person parts, frame-cut crops" : "  mining person parts", jobs, error);
}

}  // namespace ubd::train
