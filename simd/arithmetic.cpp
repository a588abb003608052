#include "simd/arithmetic.h"

#include <cstring>
#include <initializer_list>

namespace ubd {

const char* arithmetic_name(Arithmetic a) { return a == Arithmetic::kReference ? "reference" : "portable"; }

bool parse_arithmetic(const char* name, Arithmetic* out) {
  if (name == nullptr) return false;
  for (Arithmetic a : {Arithmetic::kPortable, Arithmetic::kReference})
    if (std::strcmp(name, arithmetic_name(a)) == 0) {
      *out = a;
      return true;
    }
  return false;
}

}  // namespace ubd
