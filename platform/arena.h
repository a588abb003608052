// One contiguous buffer, carved into 64-byte-aligned blocks at init time.
//
// The same layout code runs twice: first on a *measuring* arena (no buffer) that only
// adds up the bytes a configuration needs, then on the real buffer. So the size the
// caller is told up front is exactly the size the layout uses.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ubd {

class Arena {
 public:
  static constexpr std::size_t kAlign = 64;

  // Measuring arena: allocate() returns nullptr and only counts the bytes.
  Arena() = default;
  // Arena over caller memory. `buffer` need not be aligned; the arena aligns inside it.
  Arena(void* buffer, std::size_t bytes);

  // Size a measuring arena reports once a request overflowed size_t: no buffer is this big.
  static constexpr std::size_t kImpossible = SIZE_MAX;

  // Reserve `count` objects of T, aligned to kAlign. Returns nullptr when the arena is
  // measuring or when it is exhausted (then exhausted() turns true and stays true). A size
  // that overflows size_t exhausts a real arena and makes a measuring one report kImpossible.
  template <typename T>
  T* allocate(std::size_t count) {
    return static_cast<T*>(allocate_bytes(count > kImpossible / sizeof(T) ? kImpossible : count * sizeof(T)));
  }
  void* allocate_bytes(std::size_t bytes);

  bool measuring() const { return base_ == nullptr; }
  bool exhausted() const { return exhausted_; }
  std::size_t used() const { return used_; }
  std::size_t capacity() const { return capacity_; }

  // Bytes to request so that `needed` bytes fit whatever the buffer's alignment.
  // Saturating (kImpossible stays kImpossible).
  static std::size_t with_alignment_slack(std::size_t needed) { return add(needed, kAlign); }
  // a + b, or kImpossible when the sum overflows.
  static std::size_t add(std::size_t a, std::size_t b) { return a > kImpossible - b ? kImpossible : a + b; }

 private:
  std::uint8_t* base_ = nullptr;  // first aligned byte of the buffer
  std::size_t capacity_ = 0;
  std::size_t used_ = 0;
  bool exhausted_ = false;
};

}  // namespace ubd
