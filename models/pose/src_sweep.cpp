#include "models/pose/src_sweep.h"

#include <set>

#include "models/pose/src_classifier.h"

namespace ubd::pose {

std::vector<SweepSplit> viper_cv_splits(const PoseData& data, const MixOptions& mix, int folds) {
  std::vector<SweepSplit> splits;
  for (int fold = 0; fold < folds; ++fold) {
    std::vector<int> held;
    std::set<int> seen;
    SweepSplit split;
    for (std::size_t i = 0; i < data.samples.size(); ++i) {
      const PoseSample& s = data.samples[i];
      if (s.source != PoseSource::kViper || s.group % folds != fold) continue;
      if (seen.insert(s.group).second) held.push_back(s.group);
      if (!s.mirrored) split.test.push_back(i);
    }
    split.train = training_pool(data, mix, held);
    splits.push_back(std::move(split));
  }
  return splits;
}

SweepResult sweep_src(const Eigen::MatrixXf& features, const PoseData& data, const std::vector<SweepSplit>& splits,
                      const std::vector<SweepSetting>& settings, bool mirror_test) {
  SweepResult r;
  r.predicted.resize(settings.size());
  r.scores.resize(settings.size());
  for (const SweepSplit& split : splits) {
    const Dictionary dict = build_dictionary(features, data.labels, split.train);
    const DictionarySvd svd = dictionary_svd(dict);
    const Eigen::MatrixXf queries = select_columns(features, split.test);
    Eigen::MatrixXf flipped;
    if (mirror_test) {
      std::vector<std::size_t> mirrors;
      for (std::size_t i : split.test) mirrors.push_back(static_cast<std::size_t>(data.mirror_of[i]));
      flipped = select_columns(features, mirrors);
    }
    for (std::size_t i : split.test) r.truth.push_back(data.labels[i]);
    // Factorisations are shared by the rules of the same (rank, lambda).
    for (std::size_t a = 0; a < settings.size(); ++a) {
      bool done = false;
      for (std::size_t b = 0; b < a && !done; ++b)
        done = settings[b].rank == settings[a].rank && settings[b].ridge == settings[a].ridge;
      if (done) continue;
      const PinvFactors f = src_factors(svd, settings[a].rank, settings[a].ridge);
      for (std::size_t c = a; c < settings.size(); ++c) {
        if (settings[c].rank != settings[a].rank || settings[c].ridge != settings[a].ridge) continue;
        const std::vector<ClassScores> scores = src_rule_scores(dict, f, settings[c].rule, queries,
                                                                mirror_test ? &flipped : nullptr);
        for (const ClassScores& s : scores) r.predicted[c].push_back(src_label(s.data()));
        r.scores[c].insert(r.scores[c].end(), scores.begin(), scores.end());
      }
    }
  }
  return r;
}

SweepResult sum_sweeps(const std::vector<SweepResult>& runs) {
  SweepResult sum = runs.front();
  for (std::size_t r = 1; r < runs.size(); ++r)
    for (std::size_t c = 0; c < sum.scores.size(); ++c)
      for (std::size_t j = 0; j < sum.scores[c].size(); ++j)
        for (int k = 0; k < kPoseClassCount; ++k) sum.scores[c][j][k] += runs[r].scores[c][j][k];
  for (std::size_t c = 0; c < sum.scores.size(); ++c)
    for (std::size_t j = 0; j < sum.scores[c].size(); ++j) sum.predicted[c][j] = src_label(sum.scores[c][j].data());
  return sum;
}

}  // namespace ubd::pose
