// libFuzzer target: the image header check that `ubd` runs before any decoder sees a file
// (PNG, JPEG, PNM, BMP, TIFF, WebP; engine/cli/image_header.h) and the PNM decoder of builds
// without OpenCV. Whatever the bytes: no read outside them, and every size that passes the
// check is within the limits; a decoded PNM has exactly width * height * 3 bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/cli/image_header.h"
#include "engine/cli/pnm_image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An exact-size copy so that ASan sees a read one past the end.
  std::vector<std::uint8_t> bytes(data, data + size);
  ubd::cli::ImageHeader h;
  std::string error;
  const bool ok = ubd::cli::parse_image_header(bytes.data(), bytes.size(), &h, &error);
  if (ok && h.known && (h.width <= 0 || h.height <= 0)) std::abort();
  if (!ok && error.empty()) std::abort();
  std::vector<std::uint8_t> bgr;
  int w = 0, hh = 0;
  if (ubd::cli::decode_pnm(bytes.data(), bytes.size(), &bgr, &w, &hh, &error)) {
    if (w <= 0 || hh <= 0 || w > ubd::cli::kMaxImageSide || hh > ubd::cli::kMaxImageSide) std::abort();
    if (bgr.size() != static_cast<std::size_t>(w) * hh * 3) std::abort();
    // What the header check says about the same bytes agrees with the decoder.
    if (!ok || !h.known || h.width != w || h.height != hh) std::abort();
  }
  return 0;
}
