#include "engine/pose/crop_resize.h"

#include <algorithm>
#include <cmath>

namespace ubd {
namespace {

// Grey value (0..255, float) of frame pixel (x, y); x, y already clamped.
inline float grey_at(const ImageView& f, int x, int y) {
  const std::uint8_t* p = f.row(y) + static_cast<std::ptrdiff_t>(x) * bytes_per_pixel(f.format);
  switch (f.format) {
    case PixelFormat::kGray8: return p[0];
    case PixelFormat::kRgb8:
    case PixelFormat::kRgba8: return 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2];
    case PixelFormat::kBgr8:
    case PixelFormat::kBgra8: return 0.299f * p[2] + 0.587f * p[1] + 0.114f * p[0];
  }
  return 0.0f;
}

}  // namespace

Status validate_pose_box(const ImageView& frame, const Box& box) {
  const Status s = validate(frame);
  if (s != Status::kOk) return s;
  if (!std::isfinite(box.x) || !std::isfinite(box.y) || !std::isfinite(box.w) || !std::isfinite(box.h))
    return Status::kBadBox;
  if (box.w < kMinPoseBoxSide || box.h < kMinPoseBoxSide) return Status::kBadBox;
  const double ix = std::min<double>(box.x + box.w, frame.width) - std::max<double>(box.x, 0.0);
  const double iy = std::min<double>(box.y + box.h, frame.height) - std::max<double>(box.y, 0.0);
  if (ix <= 0 || iy <= 0) return Status::kBadBox;
  if (ix * iy < kMinPoseBoxInside * static_cast<double>(box.w) * box.h) return Status::kBadBox;
  return Status::kOk;
}

namespace {

// One output sample's place along an axis: the two clamped source indices either side and the
// weight of the second.
struct AxisSample {
  int i0, i1;
  float w;
};

// Sample k of n over [start, start + n * step) on an axis of `size` pixels (centres at +0.5).
inline AxisSample axis_sample(float start, float step, int k, int size) {
  // Clamped before the int conversion: far-away sample points only ever read the border.
  const float s = std::clamp(start + (static_cast<float>(k) + 0.5f) * step - 0.5f, -1.0f, static_cast<float>(size));
  const float f = std::floor(s);
  return AxisSample{std::clamp(static_cast<int>(f), 0, size - 1), std::clamp(static_cast<int>(f) + 1, 0, size - 1),
                    s - f};
}

// The sampling grid of crop_resize_*: calls put(i, j, x0, x1, y0, y1, wx, wy) for each output
// pixel with its four clamped neighbours and bilinear weights.
template <typename Put>
Status sample_box(const ImageView& frame, const Box& box, int n, Put put) {
  if (n < 1) return Status::kBadConfig;
  const Status s = validate_pose_box(frame, box);
  if (s != Status::kOk) return s;
  const float step_x = box.w / static_cast<float>(n), step_y = box.h / static_cast<float>(n);
  for (int i = 0; i < n; ++i) {
    const AxisSample y = axis_sample(box.y, step_y, i, frame.height);
    for (int j = 0; j < n; ++j) {
      const AxisSample x = axis_sample(box.x, step_x, j, frame.width);
      put(i, j, x.i0, x.i1, y.i0, y.i1, x.w, y.w);
    }
  }
  return Status::kOk;
}

inline std::uint8_t round_u8(float v) { return static_cast<std::uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f)); }

// Channel c (0 B, 1 G, 2 R) of frame pixel (x, y); grey frames give their value to all three.
inline float bgr_at(const ImageView& f, int x, int y, int c) {
  const std::uint8_t* p = f.row(y) + static_cast<std::ptrdiff_t>(x) * bytes_per_pixel(f.format);
  switch (f.format) {
    case PixelFormat::kGray8: return p[0];
    case PixelFormat::kRgb8:
    case PixelFormat::kRgba8: return p[2 - c];
    case PixelFormat::kBgr8:
    case PixelFormat::kBgra8: return p[c];
  }
  return 0.0f;
}

}  // namespace

Status crop_resize_grey(const ImageView& frame, const Box& box, int n, std::uint8_t* out) {
  if (out == nullptr) return Status::kNullPointer;
  return sample_box(frame, box, n, [&](int i, int j, int x0, int x1, int y0, int y1, float wx, float wy) {
    const float top = (1 - wx) * grey_at(frame, x0, y0) + wx * grey_at(frame, x1, y0);
    const float bottom = (1 - wx) * grey_at(frame, x0, y1) + wx * grey_at(frame, x1, y1);
    out[i * n + j] = round_u8((1 - wy) * top + wy * bottom);
  });
}

Status crop_resize_bgr(const ImageView& frame, const Box& box, int n, std::uint8_t* out) {
  if (out == nullptr) return Status::kNullPointer;
  return sample_box(frame, box, n, [&](int i, int j, int x0, int x1, int y0, int y1, float wx, float wy) {
    for (int c = 0; c < 3; ++c) {
      const float top = (1 - wx) * bgr_at(frame, x0, y0, c) + wx * bgr_at(frame, x1, y0, c);
      const float bottom = (1 - wx) * bgr_at(frame, x0, y1, c) + wx * bgr_at(frame, x1, y1, c);
      out[(i * n + j) * 3 + c] = round_u8((1 - wy) * top + wy * bottom);
    }
  });
}

void halve_grey(const std::uint8_t* in, int n, std::uint8_t* out) {
  const int h = n / 2;
  for (int i = 0; i < h; ++i)
    for (int j = 0; j < h; ++j) {
      const int sum = in[(2 * i) * n + 2 * j] + in[(2 * i) * n + 2 * j + 1] + in[(2 * i + 1) * n + 2 * j] +
                      in[(2 * i + 1) * n + 2 * j + 1];
      out[i * h + j] = static_cast<std::uint8_t>((sum + 2) / 4);
    }
}

}  // namespace ubd
