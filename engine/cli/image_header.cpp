#include "engine/cli/image_header.h"

#include <cstdio>
#include <cstring>
#include <vector>

namespace ubd::cli {
namespace {

std::uint32_t be16(const std::uint8_t* p) { return (std::uint32_t(p[0]) << 8) | p[1]; }
std::uint32_t be32(const std::uint8_t* p) { return (be16(p) << 16) | be16(p + 2); }
std::uint32_t le16(const std::uint8_t* p) { return (std::uint32_t(p[1]) << 8) | p[0]; }
std::uint32_t le32(const std::uint8_t* p) { return (le16(p + 2) << 16) | le16(p); }

bool fail(std::string* error, const char* format, const char* what) {
  *error = std::string("broken ") + format + " header: " + what;
  return false;
}

bool parse_png(const std::uint8_t* d, std::size_t n, ImageHeader* h, std::string* error) {
  // Signature (8), IHDR length (4), "IHDR" (4), width (4), height (4).
  if (n < 24) return fail(error, "PNG", "truncated before the image size");
  if (std::memcmp(d + 12, "IHDR", 4) != 0) return fail(error, "PNG", "first chunk is not IHDR");
  h->width = be32(d + 16);
  h->height = be32(d + 20);
  return true;
}

bool parse_jpeg(const std::uint8_t* d, std::size_t n, ImageHeader* h, std::string* error) {
  std::size_t i = 2;
  while (i + 4 <= n) {
    if (d[i] != 0xFF) return fail(error, "JPEG", "marker expected");
    const std::uint8_t m = d[i + 1];
    if (m == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (m == 0xD8 || m == 0x01 || (m >= 0xD0 && m <= 0xD7)) {  // markers without a length
      i += 2;
      continue;
    }
    if (m == 0xD9 || m == 0xDA) return fail(error, "JPEG", "no frame header before the image data");
    const std::uint32_t length = be16(d + i + 2);
    if (length < 2) return fail(error, "JPEG", "segment length below 2");
    // SOF0..SOF15 except DHT (C4), JPG (C8), DAC (CC).
    if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
      if (i + 9 > n) return fail(error, "JPEG", "truncated frame header");
      h->height = be16(d + i + 5);
      h->width = be16(d + i + 7);
      // Height 0 means "defined by a DNL marker later": the decoder decides; treat as unknown.
      if (h->height == 0) return true;
      return true;
    }
    i += 2 + length;
  }
  // The frame header lies beyond the bytes read (huge EXIF block): leave it to the decoder.
  h->width = h->height = -1;
  return true;
}

// PNM: "P<n>" then width, height (and maxval) as decimal text separated by whitespace or comments.
bool parse_pnm(const std::uint8_t* d, std::size_t n, ImageHeader* h, std::string* error) {
  std::size_t i = 2;
  std::int64_t values[2] = {0, 0};
  for (std::int64_t& v : values) {
    for (;;) {
      while (i < n && (d[i] == ' ' || d[i] == '\t' || d[i] == '\n' || d[i] == '\r' || d[i] == '\v' || d[i] == '\f'))
        ++i;
      if (i < n && d[i] == '#') {
        while (i < n && d[i] != '\n') ++i;
        continue;
      }
      break;
    }
    if (i >= n || d[i] < '0' || d[i] > '9') return fail(error, "PNM", "expected the image size as decimal numbers");
    v = 0;
    while (i < n && d[i] >= '0' && d[i] <= '9') {
      v = v * 10 + (d[i] - '0');
      if (v > (std::int64_t(1) << 40)) return fail(error, "PNM", "image size out of range");
      ++i;
    }
  }
  h->width = values[0];
  h->height = values[1];
  return true;
}

bool parse_bmp(const std::uint8_t* d, std::size_t n, ImageHeader* h, std::string* error) {
  if (n < 26) return fail(error, "BMP", "truncated before the image size");
  const std::uint32_t info = le32(d + 14);
  if (info == 12) {  // OS/2 BITMAPCOREHEADER: 16-bit sizes
    h->width = le16(d + 18);
    h->height = le16(d + 20);
    return true;
  }
  h->width = static_cast<std::int32_t>(le32(d + 18));
  const std::int32_t height = static_cast<std::int32_t>(le32(d + 22));
  h->height = height < 0 ? -static_cast<std::int64_t>(height) : height;  // negative: top-down rows
  return true;
}

bool parse_webp(const std::uint8_t* d, std::size_t n, ImageHeader* h, std::string* error) {
  if (n < 30) return fail(error, "WebP", "truncated before the image size");
  if (std::memcmp(d + 12, "VP8 ", 4) == 0) {
    h->width = le16(d + 26) & 0x3FFF;
    h->height = le16(d + 28) & 0x3FFF;
  } else if (std::memcmp(d + 12, "VP8L", 4) == 0) {
    const std::uint32_t b = le32(d + 21);
    h->width = (b & 0x3FFF) + 1;
    h->height = ((b >> 14) & 0x3FFF) + 1;
  } else if (std::memcmp(d + 12, "VP8X", 4) == 0) {
    h->width = 1 + (std::uint32_t(d[24]) | (std::uint32_t(d[25]) << 8) | (std::uint32_t(d[26]) << 16));
    h->height = 1 + (std::uint32_t(d[27]) | (std::uint32_t(d[28]) << 8) | (std::uint32_t(d[29]) << 16));
  } else {
    return fail(error, "WebP", "unknown chunk");
  }
  return true;
}

// TIFF: the first IFD's ImageWidth (256) and ImageLength (257) tags.
bool parse_tiff(const std::uint8_t* d, std::size_t n, ImageHeader* h, std::string* error) {
  const bool le = d[0] == 'I';
  auto u16 = [&](std::size_t at) { return le ? le16(d + at) : be16(d + at); };
  auto u32 = [&](std::size_t at) { return le ? le32(d + at) : be32(d + at); };
  if (n < 8) return fail(error, "TIFF", "truncated header");
  const std::uint32_t ifd = u32(4);
  if (ifd < 8 || std::size_t(ifd) + 2 > n) {
    h->width = h->height = -1;  // IFD beyond what was read: the decoder decides
    return true;
  }
  const std::uint32_t count = u16(ifd);
  h->width = h->height = -1;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::size_t e = std::size_t(ifd) + 2 + std::size_t(k) * 12;
    if (e + 12 > n) break;
    const std::uint32_t tag = u16(e), type = u16(e + 2);
    const std::int64_t value = type == 3 ? std::int64_t(u16(e + 8)) : std::int64_t(u32(e + 8));
    if (tag == 256) h->width = value;
    if (tag == 257) h->height = value;
  }
  return true;
}

}  // namespace

bool parse_image_header(const std::uint8_t* d, std::size_t n, ImageHeader* h, std::string* error) {
  *h = ImageHeader{};
  bool ok = true;
  if (n >= 8 && std::memcmp(d, "\x89PNG\r\n\x1a\n", 8) == 0) {
    h->format = "png";
    ok = parse_png(d, n, h, error);
  } else if (n >= 3 && d[0] == 0xFF && d[1] == 0xD8 && d[2] == 0xFF) {
    h->format = "jpeg";
    ok = parse_jpeg(d, n, h, error);
  } else if (n >= 2 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6') {
    h->format = "pnm";
    ok = parse_pnm(d, n, h, error);
  } else if (n >= 2 && d[0] == 'B' && d[1] == 'M') {
    h->format = "bmp";
    ok = parse_bmp(d, n, h, error);
  } else if (n >= 12 && std::memcmp(d, "RIFF", 4) == 0 && std::memcmp(d + 8, "WEBP", 4) == 0) {
    h->format = "webp";
    ok = parse_webp(d, n, h, error);
  } else if (n >= 4 && (std::memcmp(d, "II*\0", 4) == 0 || std::memcmp(d, "MM\0*", 4) == 0)) {
    h->format = "tiff";
    ok = parse_tiff(d, n, h, error);
  } else {
    return true;  // not an image format we know: the decoder says what it is
  }
  if (!ok) return false;
  if (h->width < 0 || h->height < 0) return true;  // size not within the bytes read
  if (h->width == 0 || h->height == 0) {
    *error = std::string("broken ") + h->format + " header: zero width or height";
    return false;
  }
  h->known = true;
  return true;
}

std::string image_size_error(std::int64_t width, std::int64_t height) {
  if (width <= kMaxImageSide && height <= kMaxImageSide && width * height <= kMaxImagePixels) return "";
  char b[200];
  std::snprintf(b, sizeof b, "image is %lldx%lld pixels; ubd's limit is %d pixels per side and %.0f Mpixel",
                static_cast<long long>(width), static_cast<long long>(height), kMaxImageSide,
                static_cast<double>(kMaxImagePixels) / 1e6);
  return b;
}

bool check_image_file(const std::string& path, ImageHeader* header, std::string* error) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = "cannot open image " + path;
    return false;
  }
  std::vector<std::uint8_t> head(64 * 1024);
  const std::size_t n = std::fread(head.data(), 1, head.size(), f);
  const bool read_error = std::ferror(f) != 0;
  std::fclose(f);
  if (read_error) {
    *error = "cannot read image " + path;
    return false;
  }
  std::string why;
  if (!parse_image_header(head.data(), n, header, &why)) {
    *error = path + ": " + why;
    return false;
  }
  if (!header->known) return true;
  const std::string size = image_size_error(header->width, header->height);
  if (!size.empty()) {
    *error = path + ": " + size;
    return false;
  }
  return true;
}

}  // namespace ubd::cli
