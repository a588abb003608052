#include "models/importer/mat_precheck.h"

#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/cli/input_file.h"

namespace ubd::mat {
namespace {

constexpr std::uint32_t miINT8 = 1, miINT32 = 5, miUINT32 = 6, miMATRIX = 14, miCOMPRESSED = 15;
constexpr int mxCELL = 1, mxSTRUCT = 2, mxOBJECT = 3, mxSPARSE = 5;

struct Walker {
  bool swap = false;
  std::string error;

  std::uint32_t u32(const std::uint8_t* p) const {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return swap ? __builtin_bswap32(v) : v;
  }
  bool fail(const std::string& what) {
    error = what;
    return false;
  }

  // One tag at d[*at..end): type, payload start and length; advances *at past the padded element.
  bool tag(const std::uint8_t* d, std::size_t end, std::size_t* at, std::uint32_t* type, std::size_t* start,
           std::size_t* length) {
    if (end - *at < 8) return fail("truncated element tag");
    const std::uint32_t t = u32(d + *at), n = u32(d + *at + 4);
    if ((t >> 16) != 0) {  // small element: 2-byte length, 2-byte type, data in the tag's second word
      *type = t & 0xFFFF;
      *length = t >> 16;
      if (*length > 4) return fail("small element longer than 4 bytes");
      *start = *at + 4;
      *at += 8;
      return true;
    }
    *type = t;
    *length = n;
    *start = *at + 8;
    if (n > end - *start) return fail("element of " + std::to_string(n) + " bytes runs past its container");
    // Compressed elements are not padded; every other one to a multiple of 8.
    const std::size_t padded = t == miCOMPRESSED ? n : (static_cast<std::size_t>(n) + 7) / 8 * 8;
    *at = *start + (padded <= end - *start ? padded : end - *start);
    return true;
  }

  bool matrix(const std::uint8_t* d, std::size_t begin, std::size_t end, int depth) {
    if (depth > kMaxDepth) return fail("arrays nested deeper than " + std::to_string(kMaxDepth));
    if (begin == end) return true;  // an empty matrix element (allowed for empty cells)
    std::size_t at = begin, start, length;
    std::uint32_t type;
    if (!tag(d, end, &at, &type, &start, &length)) return false;
    if (type != miUINT32 || length < 8) return fail("array flags missing");
    const int cls = static_cast<int>(u32(d + start) & 0xFF);
    if (!tag(d, end, &at, &type, &start, &length)) return false;
    if (type != miINT32 || length < 8 || length % 4 != 0) return fail("array dimensions missing");
    std::uint64_t elements = 1;
    for (std::size_t k = 0; k < length / 4; ++k) {
      const std::int32_t dim = static_cast<std::int32_t>(u32(d + start + 4 * k));
      if (dim < 0) return fail("negative array dimension");
      elements *= static_cast<std::uint64_t>(dim);
      if (elements > (std::uint64_t(1) << 40)) return fail("array dimensions claim more than 2^40 elements");
    }
    if (!tag(d, end, &at, &type, &start, &length)) return false;  // array name
    if (type != miINT8) return fail("array name missing");
    const std::size_t rest = end - at;  // what the contents can occupy
    const std::string claim = std::to_string(elements) + " elements in " + std::to_string(rest) + " bytes";
    if (cls == mxSTRUCT || cls == mxOBJECT) {
      if (cls == mxOBJECT) {
        if (!tag(d, end, &at, &type, &start, &length)) return false;  // class name
      }
      if (!tag(d, end, &at, &type, &start, &length)) return false;
      if (type != miINT32 || length != 4) return fail("struct field name length missing");
      const std::uint32_t name_len = u32(d + start);
      if (!tag(d, end, &at, &type, &start, &length)) return false;
      if (type != miINT8) return fail("struct field names missing");
      if (name_len == 0 && length != 0) return fail("struct field name length 0");
      const std::uint64_t fields = name_len == 0 ? 0 : length / name_len;
      if (fields != 0 && elements * fields > (end - at) / 8)
        return fail("struct claims " + std::to_string(elements) + " x " + std::to_string(fields) + " fields in " +
                    std::to_string(end - at) + " bytes");
      for (std::uint64_t k = 0; k < elements * fields; ++k)
        if (!child(d, end, &at, depth)) return false;
      return true;
    }
    if (cls == mxCELL) {
      if (elements > rest / 8) return fail("cell array claims " + claim);
      for (std::uint64_t k = 0; k < elements; ++k)
        if (!child(d, end, &at, depth)) return false;
      return true;
    }
    if (cls == mxSPARSE) return true;  // sizes come from the index arrays, which matio reads as stored
    // Numeric, char, logical: the data element holds every element (at least a byte each).
    if (elements > rest) return fail("array claims " + claim);
    return true;
  }

  bool child(const std::uint8_t* d, std::size_t end, std::size_t* at, int depth) {
    std::size_t start, length;
    std::uint32_t type;
    if (!tag(d, end, at, &type, &start, &length)) return false;
    if (type != miMATRIX) return fail("struct field or cell is not an array");
    return matrix(d, start, start + length, depth + 1);
  }

  bool variables(const std::uint8_t* d, std::size_t begin, std::size_t end, bool inflated) {
    std::size_t at = begin;
    while (at < end) {
      if (end - at < 8) return inflated ? fail("truncated variable") : true;  // trailing padding
      std::size_t start, length;
      std::uint32_t type;
      if (!tag(d, end, &at, &type, &start, &length)) return false;
      if (type == miMATRIX) {
        if (!matrix(d, start, start + length, 0)) return false;
      } else if (type == miCOMPRESSED) {
        if (inflated) return fail("compressed element inside a compressed one");
        std::vector<std::uint8_t> out;
        if (!inflate_capped(d + start, length, &out)) return false;
        if (!variables(out.data(), 0, out.size(), true)) return false;
      }
    }
    return true;
  }

  bool inflate_capped(const std::uint8_t* in, std::size_t n, std::vector<std::uint8_t>* out) {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return fail("zlib unavailable");
    z.next_in = const_cast<Bytef*>(in);
    z.avail_in = static_cast<uInt>(n);
    std::uint8_t buf[1 << 16];
    int r = Z_OK;
    while (r != Z_STREAM_END) {
      z.next_out = buf;
      z.avail_out = sizeof buf;
      r = inflate(&z, Z_NO_FLUSH);
      if (r != Z_OK && r != Z_STREAM_END) {
        // A stream cut short is still checked as far as it goes (matio reads it the same way).
        if (r == Z_BUF_ERROR && z.avail_in == 0) break;
        inflateEnd(&z);
        return fail("corrupt compressed variable");
      }
      out->insert(out->end(), buf, buf + (sizeof buf - z.avail_out));
      if (out->size() > kMaxInflatedBytes) {
        inflateEnd(&z);
        return fail("a compressed variable inflates to more than " + std::to_string(kMaxInflatedBytes >> 20) + " MB");
      }
      if (z.avail_in == 0 && r != Z_STREAM_END && z.avail_out != 0) break;
    }
    inflateEnd(&z);
    return true;
  }
};

}  // namespace

bool precheck_mat_bytes(const std::uint8_t* d, std::size_t size, std::string* error) {
  if (size < 128) {
    *error = "not a MAT v5 file (shorter than its 128-byte header)";
    return false;
  }
  const std::uint16_t version = static_cast<std::uint16_t>(d[124] | (d[125] << 8));
  Walker w;
  if (d[126] == 'I' && d[127] == 'M') {
    w.swap = false;
  } else if (d[126] == 'M' && d[127] == 'I') {
    w.swap = true;
  } else {
    *error = "not a MAT v5 file (no endian indicator)";
    return false;
  }
  const std::uint16_t v = w.swap ? static_cast<std::uint16_t>((version >> 8) | (version << 8)) : version;
  if (v == 0x0200) {
    *error = "MAT v7.3 (HDF5) files are not supported; save with -v7";
    return false;
  }
  if (!w.variables(d, 128, size, false)) {
    *error = "malformed MAT file: " + w.error;
    return false;
  }
  return true;
}

bool precheck_mat_file(const std::string& path, std::string* error) {
  constexpr std::size_t kMaxBytes = std::size_t(1) << 30;
  std::vector<std::uint8_t> bytes;
  if (!cli::read_whole_file(path, &bytes, error, "", kMaxBytes + 1)) return false;
  if (bytes.size() > kMaxBytes) {
    *error = path + ": larger than 1 GiB";
    return false;
  }
  std::string why;
  if (!precheck_mat_bytes(bytes.data(), bytes.size(), &why)) {
    *error = why.rfind("not a MAT", 0) == 0 ? "cannot open " + path + " as a MAT file: " + why : path + ": " + why;
    return false;
  }
  return true;
}

}  // namespace ubd::mat
