// A moving window of rows of a frame, held in arena planes: rows [origin, origin + capacity)
// of up to kMaxPlanes planes that share one stride. ChannelComputer's strip pipeline appends a
// stage's new rows at the bottom and drops the rows no later stage reads from the top, so a
// row that one strip made is reused by the next instead of being computed again.
//
// RowStash keeps a few rows aside while a kernel overwrites them: a kernel run on a band of
// rows applies its border rule at the band's first row, which would spoil a row that is
// already final; the pipeline stashes those rows before the run and puts them back after.
#pragma once

#include <cstddef>
#include <cstring>

namespace ubd {

struct RollingRows {
  static constexpr int kMaxPlanes = 3;
  float* plane[kMaxPlanes] = {nullptr, nullptr, nullptr};
  int planes = 0;
  std::ptrdiff_t stride = 0;  // floats
  int capacity = 0;           // rows
  int origin = 0;             // frame row held in row 0 of the planes

  float* row(int i, int y) const { return plane[i] + static_cast<std::ptrdiff_t>(y - origin) * stride; }
  // Whether frame rows [begin, end) fit the window as it stands.
  bool holds(int begin, int end) const { return begin >= origin && end <= origin + capacity; }
  void reset() { origin = 0; }
  // Makes `first` the window's top row, keeping the rows [first, end) already made.
  void drop_rows_before(int first, int end) {
    if (first <= origin) return;
    if (end > first)
      for (int i = 0; i < planes; ++i)
        std::memmove(plane[i], row(i, first),
                     static_cast<std::size_t>(end - first) * static_cast<std::size_t>(stride) * sizeof(float));
    origin = first;
  }
};

// Up to `rows` rows of the first `planes` planes of a RollingRows, set aside and put back.
struct RowStash {
  float* data = nullptr;  // rows * planes rows of the window's stride
  int rows = 0;
  int planes = 0;
  int begin = 0, end = 0;  // frame rows held

  // Keeps rows [first, last) (at most `rows` of them) of the first `planes` planes of `from`.
  bool keep(const RollingRows& from, int first, int last) {
    if (last - first > rows || from.planes < planes) return false;
    begin = first;
    end = last > first ? last : first;
    for (int i = 0; i < planes; ++i)
      for (int y = begin; y < end; ++y) std::memcpy(slot(from, i, y), from.row(i, y), row_bytes(from));
    return true;
  }
  void put_back(const RollingRows& to) const {
    for (int i = 0; i < planes; ++i)
      for (int y = begin; y < end; ++y) std::memcpy(to.row(i, y), slot(to, i, y), row_bytes(to));
  }

 private:
  float* slot(const RollingRows& r, int i, int y) const {
    return data + (static_cast<std::ptrdiff_t>(i) * rows + (y - begin)) * r.stride;
  }
  static std::size_t row_bytes(const RollingRows& r) { return static_cast<std::size_t>(r.stride) * sizeof(float); }
};

}  // namespace ubd
