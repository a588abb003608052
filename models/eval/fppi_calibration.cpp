#include "models/eval/fppi_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace ubd::eval {

bool score_at_fppi(std::vector<float> scores, int images, double fppi, double* score, std::string* error) {
  if (images <= 0 || !(fppi > 0)) {
    *error = "no images or a non-positive FPPI point";
    return false;
  }
  const long k = std::max(1L, std::lround(fppi * images));
  if (static_cast<long>(scores.size()) < k) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%zu false positives on %d images never reach FPPI %g (needs %ld)", scores.size(),
                  images, fppi, k);
    *error = buf;
    return false;
  }
  std::nth_element(scores.begin(), scores.begin() + (k - 1), scores.end(), std::greater<float>());
  *score = scores[static_cast<std::size_t>(k - 1)];
  return true;
}

bool affine_through(double ref_hi, double ref_lo, double member_hi, double member_lo, double* scale, double* offset,
                    std::string* error) {
  if (!(ref_lo > ref_hi) || !(member_lo > member_hi)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "scores at the two FPPI points do not increase (reference %g -> %g, member %g -> %g): "
                  "choose points further apart or use more negatives",
                  ref_hi, ref_lo, member_hi, member_lo);
    *error = buf;
    return false;
  }
  *scale = (ref_lo - ref_hi) / (member_lo - member_hi);
  *offset = ref_hi - *scale * member_hi;
  return true;
}

}  // namespace ubd::eval
