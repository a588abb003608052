#include "models/trainer/street_negatives.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "models/trainer/image_folder.h"

namespace ubd::train {
namespace fs = std::filesystem;

bool StreetMasks::load(const std::string& dir, int limit, int margin, std::vector<std::string>* frames,
                       std::string* error) {
  masks_.clear();
  if (!list_images((fs::path(dir) / "frames").string(), frames, error)) return false;
  if (limit > 0 && static_cast<int>(frames->size()) > limit) frames->resize(static_cast<std::size_t>(limit));
  const cv::Mat kernel = margin > 0
                             ? cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * margin + 1, 2 * margin + 1))
                             : cv::Mat();
  for (const std::string& f : *frames) {
    const std::string mask_path = (fs::path(dir) / "person_masks" / (fs::path(f).stem().string() + ".png")).string();
    if (!fs::is_regular_file(mask_path)) {
      *error = "street frame " + f + " has no person mask " + mask_path;
      return false;
    }
    cv::Mat mask = cv::imread(mask_path, cv::IMREAD_GRAYSCALE);
    if (mask.empty()) {
      *error = "cannot read person mask " + mask_path;
      return false;
    }
    cv::Mat frame = cv::imread(f, cv::IMREAD_COLOR);
    if (frame.empty()) {
      *error = "cannot read image " + f;
      return false;
    }
    if (mask.cols != frame.cols || mask.rows != frame.rows) {
      *error = "person mask " + mask_path + " is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
               " but its frame " + f + " is " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows);
      return false;
    }
    cv::Mat bin = mask > 127;
    if (margin > 0) cv::dilate(bin, bin, kernel);
    Mask m;
    m.cols = (bin.cols + kMaskCell - 1) / kMaskCell;
    m.rows = (bin.rows + kMaskCell - 1) / kMaskCell;
    m.integral.assign(static_cast<std::size_t>((m.rows + 1) * (m.cols + 1)), 0);
    for (int r = 0; r < m.rows; ++r) {
      std::uint32_t row_sum = 0;
      for (int c = 0; c < m.cols; ++c) {
        bool any = false;
        for (int y = r * kMaskCell; y < std::min(bin.rows, (r + 1) * kMaskCell) && !any; ++y)
          for (int x = c * kMaskCell; x < std::min(bin.cols, (c + 1) * kMaskCell) && !any; ++x)
            any = bin.at<std::uint8_t>(y, x) != 0;
        row_sum += any;
        m.integral[static_cast<std::size_t>((r + 1) * (m.cols + 1) + c + 1)] =
            m.integral[static_cast<std::size_t>(r * (m.cols + 1) + c + 1)] + row_sum;
      }
    }
    masks_.push_back(std::move(m));
  }
  return true;
}

bool StreetMasks::clear(std::size_t frame, const Box& b) const {
  const Mask& m = masks_[frame];
  const int c0 = std::clamp(static_cast<int>(std::floor(b.x / kMaskCell)), 0, m.cols);
  const int r0 = std::clamp(static_cast<int>(std::floor(b.y / kMaskCell)), 0, m.rows);
  const int c1 = std::clamp(static_cast<int>(std::ceil((b.x + b.w) / kMaskCell)), 0, m.cols);
  const int r1 = std::clamp(static_cast<int>(std::ceil((b.y + b.h) / kMaskCell)), 0, m.rows);
  if (c1 <= c0 || r1 <= r0) return true;  // wholly outside the frame
  const auto at = [&](int r, int c) { return m.integral[static_cast<std::size_t>(r * (m.cols + 1) + c)]; };
  return at(r1, c1) - at(r0, c1) - at(r1, c0) + at(r0, c0) == 0;
}

}  // namespace ubd::train
