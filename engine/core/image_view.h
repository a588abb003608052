// A non-owning view of an 8-bit frame, as the camera driver hands it over.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/core/status.h"

namespace ubd {

enum class PixelFormat { kRgb8, kBgr8, kRgba8, kBgra8, kGray8 };

inline int bytes_per_pixel(PixelFormat f) {
  switch (f) {
    case PixelFormat::kRgb8:
    case PixelFormat::kBgr8: return 3;
    case PixelFormat::kRgba8:
    case PixelFormat::kBgra8: return 4;
    case PixelFormat::kGray8: return 1;
  }
  return 0;
}

struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;  // bytes from one row to the next (>= width * bytes_per_pixel)
  PixelFormat format = PixelFormat::kRgb8;

  const std::uint8_t* row(int y) const { return data + static_cast<std::ptrdiff_t>(y) * stride; }
};

// Checks pointer, sizes, stride and format of a view; kOk when usable.
inline Status validate(const ImageView& v) {
  if (v.data == nullptr) return Status::kNullPointer;
  if (v.width <= 0 || v.height <= 0) return Status::kBadImageSize;
  const int bpp = bytes_per_pixel(v.format);
  if (bpp == 0) return Status::kBadPixelFormat;
  if (v.stride < static_cast<std::ptrdiff_t>(v.width) * bpp) return Status::kBadStride;
  return Status::kOk;
}

}  // namespace ubd
