#include "models/trainer/tighten_folds.h"

namespace ubd::train {

std::vector<FoldFigures> two_fold_figures(const ScoreTraces& positives, const std::vector<int>& positive_image,
                                          const ScoreTraces* negatives, const std::vector<float>& base,
                                          const std::vector<double>& parameters, const ThresholdFit& fit, int threads) {
  std::vector<std::size_t> fold[2];
  for (std::size_t i = 0; i < positive_image.size(); ++i) fold[(positive_image[i] / kFoldBlock) % 2].push_back(i);
  auto rejection = [](const CascadeCost& c) {
    return c.samples ? static_cast<double>(c.rejected) / static_cast<double>(c.samples) : 0.0;
  };
  std::vector<FoldFigures> rows;
  for (double parameter : parameters) {
    FoldFigures r;
    r.parameter = parameter;
    for (int f = 0; f < 2; ++f) {
      const std::vector<std::size_t>& held_out = fold[1 - f];
      const std::vector<float> fitted = fit(parameter, fold[f]);
      r.held_out_rejection += 0.5 * rejection(cascade_cost(positives, fitted, threads, &held_out));
      r.base_held_out_rejection += 0.5 * rejection(cascade_cost(positives, base, threads, &held_out));
      if (negatives) {
        const CascadeCost n = cascade_cost(*negatives, fitted, threads);
        r.negative_pass += 0.5 * (1.0 - rejection(n));
        r.negative_mean_stages += 0.5 * n.mean_stages;
      }
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace ubd::train
