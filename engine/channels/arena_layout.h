// The two runs of one layout function (platform/arena.h): measured on a measuring arena for
// arena_bytes(), then placed in the real arena by init(). `lay_out(arena, buffers)` carves
// every buffer of a T-owned working set from `arena`, after the T itself.
#pragma once

#include <cstddef>
#include <new>

#include "platform/arena.h"

namespace ubd {

// Bytes the T and its lay_out take.
template <class T, class LayOut>
std::size_t measure_layout(LayOut&& lay_out) {
  Arena measuring;
  measuring.allocate<T>(1);
  T unplaced;  // receives null pointers: a measuring arena hands out no memory
  lay_out(measuring, &unplaced);
  return measuring.used();
}

// The T, value-initialised at the arena's next block, with its buffers carved after it; null
// when the arena is too small for them.
template <class T, class LayOut>
T* place_layout(Arena& arena, LayOut&& lay_out) {
  void* slot = arena.allocate<T>(1);
  if (slot == nullptr) return nullptr;
  T* placed = new (slot) T();
  lay_out(arena, placed);
  return arena.exhausted() ? nullptr : placed;
}

}  // namespace ubd
