#include "models/pose/pose_metrics.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include "models/common/plot.h"

namespace ubd::pose {
namespace {

double mean_class_accuracy(const Confusion& c, bool adjacent) {
  double sum = 0;
  int classes = 0;
  for (int t = 0; t < kPoseClassCount; ++t) {
    int total = 0, correct = 0;
    for (int p = 0; p < kPoseClassCount; ++p) {
      total += c[t][p];
      if (adjacent ? pose_classes_adjacent(t, p) : t == p) correct += c[t][p];
    }
    if (total == 0) continue;  // a class absent from the test set does not count
    sum += static_cast<double>(correct) / total;
    ++classes;
  }
  return classes ? sum / classes : 0.0;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

Confusion confusion_matrix(const std::vector<int>& truth, const std::vector<int>& predicted) {
  Confusion c{};
  for (std::size_t i = 0; i < truth.size() && i < predicted.size(); ++i)
    if (truth[i] >= 0 && truth[i] < kPoseClassCount && predicted[i] >= 0 && predicted[i] < kPoseClassCount)
      ++c[truth[i]][predicted[i]];
  return c;
}

double accuracy1(const Confusion& c) { return mean_class_accuracy(c, false); }
double accuracy2(const Confusion& c) { return mean_class_accuracy(c, true); }

Accuracies bootstrap_accuracies(const std::vector<int>& truth, const std::vector<int>& predicted, int rounds,
                                unsigned seed) {
  Accuracies a;
  a.count = static_cast<int>(truth.size());
  const Confusion full = confusion_matrix(truth, predicted);
  a.acc1.value = accuracy1(full);
  a.acc2.value = accuracy2(full);
  if (truth.empty()) return a;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, truth.size() - 1);
  std::vector<double> s1, s2;
  std::vector<int> t(truth.size()), p(truth.size());
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const std::size_t j = pick(rng);
      t[i] = truth[j];
      p[i] = predicted[j];
    }
    const Confusion c = confusion_matrix(t, p);
    s1.push_back(accuracy1(c));
    s2.push_back(accuracy2(c));
  }
  a.acc1.low = percentile(s1, 0.025);
  a.acc1.high = percentile(s1, 0.975);
  a.acc2.low = percentile(s2, 0.025);
  a.acc2.high = percentile(s2, 0.975);
  return a;
}

std::string confusion_text(const Confusion& c) {
  std::string out = "truth\\pred";
  char buf[32];
  for (int p = 0; p < kPoseClassCount; ++p) {
    std::snprintf(buf, sizeof buf, "%5s", pose_class_name(p));
    out += buf;
  }
  out += "  | n    acc\n";
  for (int t = 0; t < kPoseClassCount; ++t) {
    std::snprintf(buf, sizeof buf, "%-10s", pose_class_name(t));
    out += buf;
    int total = 0;
    for (int p = 0; p < kPoseClassCount; ++p) {
      std::snprintf(buf, sizeof buf, "%5d", c[t][p]);
      out += buf;
      total += c[t][p];
    }
    std::snprintf(buf, sizeof buf, "  | %-4d %.2f\n", total, total ? static_cast<double>(c[t][t]) / total : 0.0);
    out += buf;
  }
  return out;
}

bool write_confusion_png(const Confusion& c, const std::string& title, const std::string& png, std::string* error) {
  plot::HeatMap map;
  map.title = title;
  map.x_label = "predicted";
  map.y_label = "truth";
  for (int k = 0; k < kPoseClassCount; ++k) {
    map.row_labels.push_back(pose_class_name(k));
    map.col_labels.push_back(pose_class_name(k));
  }
  for (int t = 0; t < kPoseClassCount; ++t)
    for (int p = 0; p < kPoseClassCount; ++p) map.values.push_back(c[t][p]);
  map.normalise_rows = true;
  return plot::write_heat_map(map, png, error);
}

std::string format_interval(const Interval& i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f [%.2f, %.2f]", i.value, i.low, i.high);
  return buf;
}

}  // namespace ubd::pose
