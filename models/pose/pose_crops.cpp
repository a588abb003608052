#include "models/pose/pose_crops.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/pose/crop_resize.h"
#include "engine/pose/pose_features.h"
#include "engine/cli/progress.h"
#include "platform/arena.h"

namespace ubd::pose {
namespace {

// Runs fn(i) for i in [0, n) on `threads` threads; stops early once fn returns false.
template <typename Fn>
bool parallel_for(std::size_t n, int threads, Fn fn) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> ok{true};
  auto worker = [&] {
    for (std::size_t i; ok && (i = next++) < n;)
      if (!fn(i)) ok = false;
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return ok;
}

void flip_crop(std::uint8_t* c) {
  for (int y = 0; y < kPoseCropSize; ++y) std::reverse(c + y * kPoseCropSize, c + (y + 1) * kPoseCropSize);
}

void flip_colour_crop(std::uint8_t* c) {
  for (int y = 0; y < kPoseCropSize; ++y)
    for (int x = 0; x < kPoseCropSize / 2; ++x)
      for (int k = 0; k < 3; ++k)
        std::swap(c[(y * kPoseCropSize + x) * 3 + k], c[(y * kPoseCropSize + kPoseCropSize - 1 - x) * 3 + k]);
}

}  // namespace

bool make_crops(const std::vector<PoseSample>& samples, int threads, CropSet* out, std::string* error) {
  // Group samples by image so each file is decoded once (Penn-Fudan images hold several people).
  std::map<std::string, std::vector<std::size_t>> by_image;
  for (std::size_t i = 0; i < samples.size(); ++i) by_image[samples[i].image].push_back(i);
  std::vector<const std::pair<const std::string, std::vector<std::size_t>>*> images;
  for (const auto& kv : by_image) images.push_back(&kv);

  out->pixels.assign(samples.size() * kCropBytes, 0);
  out->colour.assign(samples.size() * 3 * kCropBytes, 0);
  std::mutex error_mutex;
  Progress progress("cropping", images.size());
  const bool ok = parallel_for(images.size(), threads, [&](std::size_t k) {
    const auto& [path, members] = *images[k];
    const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    if (img.empty()) {
      std::lock_guard<std::mutex> lock(error_mutex);
      *error = "cannot decode " + path;
      return false;
    }
    const ImageView view{img.data, img.cols, img.rows, static_cast<std::ptrdiff_t>(img.step[0]), PixelFormat::kBgr8};
    for (std::size_t i : members) {
      std::uint8_t* dst = out->pixels.data() + i * kCropBytes;
      std::uint8_t* colour = out->colour.data() + i * 3 * kCropBytes;
      Status s;
      const int via = samples[i].via_px;
      if (via > 0 && samples[i].box.w > via) {
        // Two steps: the box at `via` px, then that small image to 64 px.
        std::vector<std::uint8_t> small(static_cast<std::size_t>(via) * via * 3);
        s = crop_resize_bgr(view, samples[i].box, via, small.data());
        const ImageView sv{small.data(), via, via, 3 * via, PixelFormat::kBgr8};
        const Box all{0, 0, static_cast<float>(via), static_cast<float>(via)};
        if (s == Status::kOk) s = crop_resize_grey(sv, all, kPoseCropSize, dst);
        if (s == Status::kOk) s = crop_resize_bgr(sv, all, kPoseCropSize, colour);
      } else {
        s = crop_resize_grey(view, samples[i].box, kPoseCropSize, dst);
        if (s == Status::kOk) s = crop_resize_bgr(view, samples[i].box, kPoseCropSize, colour);
      }
      if (s != Status::kOk) {
        std::lock_guard<std::mutex> lock(error_mutex);
        *error = path + ": box rejected: " + status_message(s);
        return false;
      }
      if (samples[i].mirrored) flip_crop(dst), flip_colour_crop(colour);
    }
    progress.tick();
    return true;
  });
  progress.done();
  return ok;
}

bool crop_features(const CropSet& crops, const PoseFeatureSpec& spec, int threads, Eigen::MatrixXf* out,
                   std::string* error) {
  const int dims = pose_feature_dims(spec);
  if (dims == 0) {
    *error = "invalid feature set";
    return false;
  }
  out->resize(dims, static_cast<Eigen::Index>(crops.size()));
  const int workers = std::max(1, threads);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> ok{true};
  std::mutex error_mutex;
  Progress progress(std::string("features ") + pose_feature_name(spec), crops.size());
  auto worker = [&] {
    std::vector<std::uint8_t> buf(PoseFeatureExtractor::arena_bytes(spec));
    Arena arena(buf.data(), buf.size());
    PoseFeatureExtractor fx;
    Status s = fx.init(spec, arena);
    for (std::size_t i; s == Status::kOk && ok && (i = next++) < crops.size();) {
      s = fx.compute_from_crops(crops.crop(i), spec.luv() ? crops.colour_crop(i) : nullptr,
                                out->col(static_cast<Eigen::Index>(i)).data());
      progress.tick();
    }
    if (s != Status::kOk) {
      ok = false;
      std::lock_guard<std::mutex> lock(error_mutex);
      *error = std::string("feature extraction failed: ") + status_message(s);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.done();
  return ok;
}

bool write_crop_montage(const CropSet& crops, const std::vector<std::size_t>& indices, const std::string& png,
                        std::string* error) {
  constexpr int kPerRow = 8, kScale = 2, kGap = 4;
  const int n = static_cast<int>(indices.size());
  if (n == 0) {
    *error = "no crops for " + png;
    return false;
  }
  const int cell = kPoseCropSize * kScale + kGap;
  const int rows = (n + kPerRow - 1) / kPerRow;
  cv::Mat canvas(rows * cell + kGap, std::min(n, kPerRow) * cell + kGap, CV_8UC1, cv::Scalar(255));
  for (int k = 0; k < n; ++k) {
    const cv::Mat crop(kPoseCropSize, kPoseCropSize, CV_8UC1, const_cast<std::uint8_t*>(crops.crop(indices[k])));
    cv::Mat big;
    cv::resize(crop, big, cv::Size(), kScale, kScale, cv::INTER_NEAREST);
    big.copyTo(canvas(cv::Rect(kGap + (k % kPerRow) * cell, kGap + (k / kPerRow) * cell, big.cols, big.rows)));
  }
  if (!cv::imwrite(png, canvas)) {
    *error = "cannot write " + png;
    return false;
  }
  return true;
}

bool write_mean_crop(const CropSet& crops, const std::vector<std::size_t>& indices, const std::string& png,
                     std::string* error) {
  if (indices.empty()) {
    *error = "no crops for " + png;
    return false;
  }
  cv::Mat sum = cv::Mat::zeros(kPoseCropSize, kPoseCropSize, CV_64FC1);
  for (std::size_t i : indices) {
    const cv::Mat crop(kPoseCropSize, kPoseCropSize, CV_8UC1, const_cast<std::uint8_t*>(crops.crop(i)));
    cv::Mat d;
    crop.convertTo(d, CV_64FC1);
    sum += d;
  }
  // Contrast stretched to the full range: the means of varied people are faint.
  double lo = 0, hi = 0;
  cv::minMaxLoc(sum, &lo, &hi);
  cv::Mat mean8;
  sum.convertTo(mean8, CV_8UC1, hi > lo ? 255.0 / (hi - lo) : 0.0, hi > lo ? -255.0 * lo / (hi - lo) : 128.0);
  constexpr int kScale = 4;
  cv::Mat big, colour;
  cv::resize(mean8, big, cv::Size(), kScale, kScale, cv::INTER_NEAREST);
  cv::cvtColor(big, colour, cv::COLOR_GRAY2BGR);
  for (int g = 8; g < kPoseCropSize; g += 8) {
    const cv::Scalar c = g == kPoseCropSize / 2 ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 160, 0);
    cv::line(colour, {g * kScale, 0}, {g * kScale, colour.rows - 1}, c, 1);
    cv::line(colour, {0, g * kScale}, {colour.cols - 1, g * kScale}, c, 1);
  }
  if (!cv::imwrite(png, colour)) {
    *error = "cannot write " + png;
    return false;
  }
  return true;
}

}  // namespace ubd::pose
