// Counts heap allocation calls made by this test binary (operator new in every form, and
// malloc/calloc/realloc when not under a sanitizer, whose runtime owns malloc).
// Linking this file into a test replaces the global allocation functions. An operator new
// that reaches a counted malloc counts twice: the count is for "zero or not", not accounting.
#pragma once

#include <cstddef>

namespace ubd::test {

std::size_t allocation_count();

// Allocations made while an AllocationScope is alive.
class AllocationScope {
 public:
  AllocationScope() : start_(allocation_count()) {}
  std::size_t allocations() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace ubd::test
