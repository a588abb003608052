// A binary PNM (P5 grey, P6 RGB; maxval up to 65535) reader to 8-bit BGR: the image decoder of
// the runtime command where OpenCV is not available (cross builds for the boards).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ubd::cli {

// Decodes `size` bytes of a P5/P6 file into `bgr` (width * 3 bytes per row). The size is checked
// against image_header.h's limits before anything is allocated. false with `error` otherwise.
bool decode_pnm(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>* bgr, int* width, int* height,
                std::string* error);

}  // namespace ubd::cli
