// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib and PNG use) over a byte range.
// Table-driven with a compile-time table: no allocation, no state, safe from any thread.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ubd {

// `previous` lets a caller checksum a buffer in pieces: crc32(b, n2, crc32(a, n1)).
std::uint32_t crc32(const void* data, std::size_t bytes, std::uint32_t previous = 0);

}  // namespace ubd
