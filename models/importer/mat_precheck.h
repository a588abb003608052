// A structural check of a MAT v5 file before libmatio reads it. matio allocates what a
// variable's dimensions claim (a 392-byte file can claim 2^31 struct elements) and does not
// always survive the failed allocation; here every array's element count is bounded by the bytes
// that could actually hold it (each stored element takes at least one byte, each struct field or
// cell at least an 8-byte tag), compressed variables are inflated with a size cap, and nesting
// depth is bounded. Big- and little-endian files; MAT v4 and v7.3 (HDF5) are refused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace ubd::mat {

constexpr std::size_t kMaxInflatedBytes = 512u << 20;  // per compressed variable
constexpr int kMaxDepth = 32;

// true when `size` bytes of a MAT file are structurally sound; else false and `error`.
bool precheck_mat_bytes(const std::uint8_t* data, std::size_t size, std::string* error);
// Reads `path` (at most 1 GiB) and checks it.
bool precheck_mat_file(const std::string& path, std::string* error);

}  // namespace ubd::mat
