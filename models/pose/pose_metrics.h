// Accuracy of an 8-way pose classifier: confusion matrix (rows = truth, columns =
// prediction), acc.1 = mean over the classes present of the per-class accuracy, acc.2 = the
// same counting the two compass neighbours as correct (DESIGN.md section 5), and percentile
// bootstrap intervals (the dev set has only 3-6 people in some classes).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/pose/pose_class.h"

namespace ubd::pose {

using Confusion = std::array<std::array<int, kPoseClassCount>, kPoseClassCount>;  // [truth][prediction]

Confusion confusion_matrix(const std::vector<int>& truth, const std::vector<int>& predicted);
double accuracy1(const Confusion& c);
double accuracy2(const Confusion& c);

struct Interval {
  double value = 0, low = 0, high = 0;  // estimate and 95% percentile bootstrap interval
};
struct Accuracies {
  Interval acc1, acc2;
  int count = 0;
};
// Resamples the (truth, prediction) pairs with replacement `rounds` times (fixed seed).
Accuracies bootstrap_accuracies(const std::vector<int>& truth, const std::vector<int>& predicted, int rounds = 2000,
                                unsigned seed = 12345);

std::string confusion_text(const Confusion& c);
bool write_confusion_png(const Confusion& c, const std::string& title, const std::string& png, std::string* error);
std::string format_interval(const Interval& i);  // "0.52 [0.44, 0.60]"

}  // namespace ubd::pose
