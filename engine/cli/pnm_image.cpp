#include "engine/cli/pnm_image.h"

#include <algorithm>

#include "engine/cli/image_header.h"

namespace ubd::cli {
namespace {

bool is_space(std::uint8_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// Next decimal field of the header, skipping whitespace and comments.
bool field(const std::uint8_t* d, std::size_t n, std::size_t* i, std::int64_t* value) {
  for (;;) {
    while (*i < n && is_space(d[*i])) ++*i;
    if (*i < n && d[*i] == '#') {
      while (*i < n && d[*i] != '\n') ++*i;
      continue;
    }
    break;
  }
  if (*i >= n || d[*i] < '0' || d[*i] > '9') return false;
  std::int64_t v = 0;
  while (*i < n && d[*i] >= '0' && d[*i] <= '9') {
    v = v * 10 + (d[*i] - '0');
    if (v > (std::int64_t(1) << 32)) return false;
    ++*i;
  }
  *value = v;
  return true;
}

}  // namespace

bool decode_pnm(const std::uint8_t* d, std::size_t n, std::vector<std::uint8_t>* bgr, int* width, int* height,
                std::string* error) {
  if (n < 2 || d[0] != 'P' || (d[1] != '5' && d[1] != '6')) {
    *error = "not a binary PNM (P5/P6) image; this build of ubd reads PNM only";
    return false;
  }
  const int channels = d[1] == '6' ? 3 : 1;
  std::size_t i = 2;
  std::int64_t w = 0, h = 0, maxval = 0;
  if (!field(d, n, &i, &w) || !field(d, n, &i, &h) || !field(d, n, &i, &maxval) || i >= n || !is_space(d[i])) {
    *error = "broken PNM header";
    return false;
  }
  ++i;  // the single whitespace byte before the pixels
  if (w <= 0 || h <= 0 || maxval <= 0 || maxval > 65535) {
    *error = "broken PNM header: zero size or maxval outside 1..65535";
    return false;
  }
  const std::string limit = image_size_error(w, h);
  if (!limit.empty()) {
    *error = limit;
    return false;
  }
  const std::size_t sample = maxval > 255 ? 2 : 1;
  const std::size_t need = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * channels * sample;
  if (n - i < need) {
    *error = "truncated PNM: " + std::to_string(n - i) + " of " + std::to_string(need) + " pixel bytes";
    return false;
  }
  bgr->resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  const std::uint8_t* p = d + i;
  std::uint8_t* out = bgr->data();
  const std::size_t count = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  for (std::size_t k = 0; k < count; ++k) {
    std::uint8_t v[3];
    for (int c = 0; c < channels; ++c) {
      const std::uint32_t s = sample == 2 ? (std::uint32_t(p[0]) << 8) | p[1] : p[0];
      p += sample;
      // Scaled to 0..255 with rounding, as OpenCV does for maxval != 255.
      v[c] = maxval == 255
                 ? static_cast<std::uint8_t>(s)
                 : static_cast<std::uint8_t>((std::min<std::uint32_t>(s, maxval) * 255u + maxval / 2) / maxval);
    }
    if (channels == 1) v[1] = v[2] = v[0];
    out[0] = v[2];  // PNM is RGB, frames are BGR
    out[1] = v[1];
    out[2] = v[0];
    out += 3;
  }
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
  return true;
}

}  // namespace ubd::cli
