// Score calibration of detector bundle members on person-free images: every detection there
// is a false positive, so a member's false-positives-per-image curve is FPPI(t) = #{scores > t}
// / images. Two members' calibrated curves coincide at two FPPI points f_hi > f_lo (say 1 and
// 0.1) when the affine map score*scale + offset sends the member's scores at those points onto
// the reference member's. Then one score threshold means the same false-alarm rate for every
// member, and one NMS can rank their boxes against each other.
//
// USAGE
//   FppiPoint p;
//   if (!score_at_fppi(scores, images, 1.0, &p.score, &err)) ...
//   affine_through(ref_hi, ref_lo, member_hi, member_lo, &scale, &offset, &err);
#pragma once

#include <string>
#include <vector>

namespace ubd::eval {

// The score at which FPPI crosses `fppi`: the k-th highest score, k = round(fppi * images)
// (at least 1), so that a threshold just below it passes k detections. False (with `error`)
// when fewer than k detections exist: the curve never reaches that FPPI.
bool score_at_fppi(std::vector<float> scores, int images, double fppi, double* score, std::string* error);

// scale > 0 and offset with member_hi -> ref_hi and member_lo -> ref_lo (hi/lo: the scores at
// the higher/lower FPPI point, so *_lo > *_hi). False when either pair is not increasing.
bool affine_through(double ref_hi, double ref_lo, double member_hi, double member_lo, double* scale, double* offset,
                    std::string* error);

}  // namespace ubd::eval
