#include "platform/arena.h"

namespace ubd {

namespace {
// Saturates to Arena::kImpossible instead of wrapping.
std::size_t round_up(std::size_t n, std::size_t a) {
  return n > Arena::kImpossible - (a - 1) ? Arena::kImpossible : (n + a - 1) / a * a;
}
}  // namespace

Arena::Arena(void* buffer, std::size_t bytes) {
  if (buffer == nullptr) {
    exhausted_ = true;  // a real arena over no memory cannot hand anything out
    return;
  }
  const auto addr = reinterpret_cast<std::uintptr_t>(buffer);
  const std::size_t skip = round_up(addr, kAlign) - addr;
  if (skip >= bytes) {
    exhausted_ = true;
    base_ = static_cast<std::uint8_t*>(buffer);
    return;
  }
  base_ = static_cast<std::uint8_t*>(buffer) + skip;
  capacity_ = bytes - skip;
}

void* Arena::allocate_bytes(std::size_t bytes) {
  const std::size_t size = round_up(bytes == 0 ? 1 : bytes, kAlign);
  if (measuring()) {
    used_ = add(used_, size);
    return nullptr;
  }
  if (exhausted_ || size > capacity_ - used_) {
    exhausted_ = true;
    return nullptr;
  }
  void* p = base_ + used_;
  used_ += size;
  return p;
}

}  // namespace ubd
