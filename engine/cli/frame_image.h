// The pixels of one decoded frame (8-bit BGR) as the runtime command holds them: a cv::Mat when
// OpenCV does the I/O (UBD_CLI_OPENCV=1), else a plain buffer with the same members the command
// uses (data, cols, rows, step[0], empty()), filled by the PNM reader of cross builds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/image_view.h"

#if UBD_CLI_OPENCV
#include <opencv2/core.hpp>
#endif

namespace ubd::cli {

#if UBD_CLI_OPENCV
using FrameImage = cv::Mat;
#else
struct FrameImage {
  std::vector<std::uint8_t> pixels;
  unsigned char* data = nullptr;
  int cols = 0;
  int rows = 0;
  std::size_t step[1] = {0};
  bool empty() const { return data == nullptr; }
};
#endif

inline ImageView bgr_view(const FrameImage& m) {
  return ImageView{m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step[0]), PixelFormat::kBgr8};
}

// Decodes an image file to 8-bit BGR after checking its header's size against the limits
// (image_header.h). false with a one-line `error`; never throws. `warning`: what the decoder
// printed for an image it did decode (a truncated JPEG), as one line.
bool decode_image_file(const std::string& path, FrameImage* image, std::string* error, std::string* warning = nullptr);

// True when this build can decode videos and cameras and write annotated images (OpenCV).
constexpr bool kHaveVideoAndDrawing = UBD_CLI_OPENCV != 0;

}  // namespace ubd::cli
