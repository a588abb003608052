// An engine object together with the arena memory it takes at init(), sized by the object's own
// arena_bytes(): the few lines every test repeats to build a feature extractor or a classifier.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/status.h"
#include "platform/arena.h"

namespace ubd::test {

// T has `static std::size_t arena_bytes(Args...)` and `Status init(Args..., Arena&)`.
template <typename T>
class InArena : public T {
 public:
  using T::init;  // init(args..., arena) on another arena stays available
  template <typename... Args>
  Status init(const Args&... args) {
    memory_.assign(T::arena_bytes(args...), 0);
    arena_ = Arena(memory_.data(), memory_.size());
    return T::init(args..., arena_);
  }
  std::size_t arena_memory_bytes() const { return memory_.size(); }
  std::size_t arena_used() const { return arena_.used(); }

 private:
  std::vector<std::uint8_t> memory_;
  Arena arena_;
};

}  // namespace ubd::test
