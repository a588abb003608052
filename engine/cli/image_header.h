// Image dimensions read from a file's first bytes, before anything is decoded, so `ubd` refuses
// an image it cannot hold (a 69-byte PNG may claim 1,000,000 x 1,000,000 pixels) with a message
// that names the limit, and never asks the decoder for the memory. PNG, JPEG, PNM (P1-P6), BMP,
// TIFF, WebP; anything else is "unknown" and left to the decoder's own checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace ubd::cli {

// Largest image `ubd` decodes: per side and in total. A 640x480 frame needs a 13 MB detector
// arena; 16 Mpixel needs about 700 MB.
constexpr int kMaxImageSide = 8192;
constexpr std::int64_t kMaxImagePixels = 16'000'000;

struct ImageHeader {
  const char* format = "unknown";  // "png", "jpeg", "pnm", "bmp", "tiff", "webp" or "unknown"
  bool known = false;              // format recognised and dimensions read
  std::int64_t width = 0;
  std::int64_t height = 0;
};

// Reads the dimensions from the first `size` bytes of a file (the first 64 KiB suffice for every
// format handled here). Returns false with `error` when a recognised format's header is broken
// (truncated, zero or negative dimensions); true otherwise, `known` telling whether the size
// was found.
bool parse_image_header(const std::uint8_t* data, std::size_t size, ImageHeader* header, std::string* error);

// Opens `path`, parses its header and checks the size against kMaxImageSide / kMaxImagePixels.
// false with a one-line `error` naming the limit (or the header fault).
bool check_image_file(const std::string& path, ImageHeader* header, std::string* error);

// The limit check alone, e.g. for a decoded video frame: "" when within the limits.
std::string image_size_error(std::int64_t width, std::int64_t height);

}  // namespace ubd::cli
