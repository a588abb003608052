// `ubd-offline cv-pose`: model selection for the pose classifier. Every setting (feature set,
// classifier, its parameters, the training mix) is scored by K-fold cross-validation over the
// training sources, grouped by person (pose_samples.h: all crops of one person, their mirrors
// and jittered copies fall in one fold), repeated over N seeds (fold partition and dictionary
// sampling); the Penn-Fudan dev people are scored alongside, on the annotated squares and,
// with --detector, on the detector's matched boxes, for reporting only. Figures: mean and
// standard deviation over the seeds, and a 95% bootstrap interval of the seed mean (people
// resampled, the same resample scored under every seed).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include "engine/cli/command.h"
#include "models/cli/pose_args.h"
#include "models/common/plot.h"
#include "models/pose/linear_classifier.h"
#include "models/pose/pose_blob_export.h"
#include "models/pose/pose_detected.h"
#include "platform/clock.h"

namespace ubd::cli {
namespace {

using pose::PoseData;

// Predictions of one setting on a fixed list of test samples, one row per seed.
struct Runs {
  std::vector<int> truth;
  std::vector<std::vector<int>> pred;
};

struct Summary {
  double mean1 = 0, sd1 = 0, mean2 = 0, sd2 = 0;
  pose::Interval ci1, ci2;  // bootstrap interval of the seed mean
  int count = 0, seeds = 0;
};

void accuracies(const std::vector<int>& truth, const std::vector<int>& pred, const std::vector<std::size_t>& pick,
                double* a1, double* a2) {
  std::vector<int> t, p;
  t.reserve(pick.size());
  p.reserve(pick.size());
  for (std::size_t i : pick) t.push_back(truth[i]), p.push_back(pred[i]);
  const pose::Confusion c = pose::confusion_matrix(t, p);
  *a1 = pose::accuracy1(c);
  *a2 = pose::accuracy2(c);
}

Summary summarise(const Runs& r, int rounds = 1000) {
  Summary s;
  s.count = static_cast<int>(r.truth.size());
  s.seeds = static_cast<int>(r.pred.size());
  if (r.truth.empty() || r.pred.empty()) return s;
  std::vector<std::size_t> all(r.truth.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<double> a1(r.pred.size()), a2(r.pred.size());
  for (std::size_t k = 0; k < r.pred.size(); ++k) accuracies(r.truth, r.pred[k], all, &a1[k], &a2[k]);
  auto mean_sd = [](const std::vector<double>& v, double* m, double* sd) {
    *m = 0;
    for (double x : v) *m += x;
    *m /= v.size();
    double q = 0;
    for (double x : v) q += (x - *m) * (x - *m);
    *sd = v.size() > 1 ? std::sqrt(q / (v.size() - 1)) : 0;
  };
  mean_sd(a1, &s.mean1, &s.sd1);
  mean_sd(a2, &s.mean2, &s.sd2);
  std::mt19937 rng(12345);
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  std::vector<double> b1, b2;
  std::vector<std::size_t> sample(all.size());
  for (int b = 0; b < rounds; ++b) {
    for (auto& i : sample) i = pick(rng);
    double m1 = 0, m2 = 0;
    for (const auto& pred : r.pred) {
      double x1, x2;
      accuracies(r.truth, pred, sample, &x1, &x2);
      m1 += x1, m2 += x2;
    }
    b1.push_back(m1 / r.pred.size());
    b2.push_back(m2 / r.pred.size());
  }
  std::sort(b1.begin(), b1.end());
  std::sort(b2.begin(), b2.end());
  const std::size_t lo = static_cast<std::size_t>(0.025 * rounds), hi = static_cast<std::size_t>(0.975 * rounds) - 1;
  s.ci1 = {s.mean1, b1[lo], b1[hi]};
  s.ci2 = {s.mean2, b2[lo], b2[hi]};
  return s;
}

std::string fmt(double mean, double sd, const pose::Interval& ci) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%.3f ± %.3f [%.2f, %.2f]", mean, sd, ci.low, ci.high);
  return buf;
}
std::string cells(const Summary& s) {
  if (s.seeds == 0) return "- | -";
  return fmt(s.mean1, s.sd1, s.ci1) + " | " + fmt(s.mean2, s.sd2, s.ci2);
}

// Linear scores with test-time mirroring: class k of the crop plus class mirror(k) of its flip.
std::vector<int> linear_predict(const pose::LinearModel& m, const Eigen::MatrixXf& f, const PoseData& data,
                                const std::vector<std::size_t>& test, bool mirror) {
  const Eigen::MatrixXf q = pose::select_columns(f, test);
  Eigen::MatrixXf s = pose::linear_scores(m, q);
  if (mirror) {
    std::vector<std::size_t> flips;
    for (std::size_t i : test) flips.push_back(static_cast<std::size_t>(data.mirror_of[i]));
    const Eigen::MatrixXf sm = pose::linear_scores(m, pose::select_columns(f, flips));
    for (Eigen::Index j = 0; j < s.cols(); ++j)
      for (int k = 0; k < kPoseClassCount; ++k) s(k, j) += sm(mirrored_pose_class(k), j);
  }
  std::vector<int> out(test.size());
  for (std::size_t j = 0; j < test.size(); ++j) {
    int best = 0;
    for (int k = 1; k < kPoseClassCount; ++k)
      if (s(k, static_cast<Eigen::Index>(j)) > s(best, static_cast<Eigen::Index>(j))) best = k;
    out[j] = best;
  }
  return out;
}

// Appends the detector's matched dev boxes (and their mirrors) to the data; returns their
// indices (originals). Their source is Penn-Fudan, so no training pool takes them.
bool add_detected(const PoseArgs& args, PoseData* data, std::vector<std::size_t>* det, pose::BoxOffsets* offsets,
                  std::string* error) {
  std::vector<pose::PoseSample> people;
  for (std::size_t i : data->test) people.push_back(data->samples[i]);
  std::vector<pose::PoseSample> found;
  if (!pose::detect_and_match(args.detector, people, args.det_min_score, &found, offsets, error)) return false;
  const std::size_t n = found.size();
  pose::add_mirrors(&found);
  pose::CropSet crops;
  if (!pose::make_crops(found, args.data.threads, &crops, error)) return false;
  const std::size_t base = data->samples.size();
  for (std::size_t i = 0; i < found.size(); ++i) {
    data->samples.push_back(found[i]);
    data->labels.push_back(found[i].label);
    data->mirror_of.push_back(static_cast<long>(base + (i < n ? i + n : i - n)));
    if (i < n) det->push_back(base + i);
  }
  data->crops.pixels.insert(data->crops.pixels.end(), crops.pixels.begin(), crops.pixels.end());
  data->crops.colour.insert(data->crops.colour.end(), crops.colour.begin(), crops.colour.end());
  return true;
}

std::vector<std::size_t> minus(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  const std::set<std::size_t> drop(b.begin(), b.end());
  std::vector<std::size_t> out;
  for (std::size_t i : a)
    if (!drop.count(i)) out.push_back(i);
  return out;
}

// Source kinds of the learning curve.
const char* kind_of(pose::PoseSource s) {
  switch (s) {
    case pose::PoseSource::kInria: return "inria";
    case pose::PoseSource::kViper: return "viper";
    case pose::PoseSource::kMit: return "mit";
    case pose::PoseSource::kTownCentre:
    case pose::PoseSource::kGrid:
    case pose::PoseSource::kCuhk:
    case pose::PoseSource::k3dpes: return "peta";
    default: return "other";
  }
}

struct Experiment {
  Experiment(const PoseArgs& a, const PoseData& d, const Eigen::MatrixXf& features) : args(a), data(d), f(features) {}
  const PoseArgs& args;
  const PoseData& data;
  const Eigen::MatrixXf& f;
  std::vector<std::size_t> cv_test;   // originals of the training sources, then their detector-like copies
  std::vector<int> cv_group;          // their groups
  std::size_t cv_plain = 0;           // cv_test[0, cv_plain) are the originals
  std::vector<int> groups;            // distinct groups, sorted
  std::vector<std::size_t> dev, det;  // dev people on annotated / detected boxes
  pose::MixOptions all_mix;           // the mix without a cap
  std::vector<double> lambdas;
  bool run_pinv = false, run_lasso = false, run_linear = false;

  // Groups dropped from training everywhere (learning curve); empty = none.
  std::set<int> dropped;

  // name -> runs on cv / dev / det
  std::map<std::string, Runs> cv, cv_det, on_dev, on_det;
  std::vector<std::string> order;

  Runs& slot(std::map<std::string, Runs>& m, const std::string& name, const std::vector<std::size_t>& test) {
    auto it = m.find(name);
    if (it == m.end()) {
      Runs r;
      for (std::size_t i : test) r.truth.push_back(data.labels[i]);
      it = m.emplace(name, r).first;
      if (&m == &cv && std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    }
    return it->second;
  }

  std::vector<int> excluded(const std::vector<int>& fold_groups) const {
    std::vector<int> e(fold_groups);
    e.insert(e.end(), dropped.begin(), dropped.end());
    return e;
  }

  std::string pinv_name() const {
    return "SRC pinv rank " + std::to_string(args.solver.pinv_rank) + ", <=" + std::to_string(args.mix.per_class) +
           "/class";
  }
  std::string lasso_name() const {
    char b[64];
    std::snprintf(b, sizeof(b), "SRC l1 (lambda %g), <=%d/class", args.solver.lasso.lambda, args.mix.per_class);
    return b;
  }
  static std::string linear_name(double l) {
    char b[64];
    std::snprintf(b, sizeof(b), "linear balanced ridge, lambda %g", l);
    return b;
  }

  void run_seed(unsigned seed, const pose::ClassMoments* all_moments, const std::vector<std::size_t>& full_pool) {
    std::vector<int> g = groups;
    std::mt19937 rng(1000003u * seed + 17u);
    std::shuffle(g.begin(), g.end(), rng);
    std::map<int, int> fold_of;
    for (std::size_t i = 0; i < g.size() && args.folds > 0; ++i) fold_of[g[i]] = static_cast<int>(i % args.folds);
    // Fold predictions land at their position in cv_test.
    std::map<std::string, std::vector<int>> pred;
    for (int fold = 0; fold < args.folds; ++fold) {
      std::vector<int> fold_groups;
      for (const auto& [grp, k] : fold_of)
        if (k == fold) fold_groups.push_back(grp);
      std::vector<std::size_t> test, pos;
      for (std::size_t j = 0; j < cv_test.size(); ++j)
        if (fold_of[cv_group[j]] == fold) test.push_back(cv_test[j]), pos.push_back(j);
      const std::vector<int> excl = excluded(fold_groups);
      const double t0 = monotonic_ms();
      if (run_linear) {
        const std::vector<std::size_t> kept = pose::training_pool(data, all_mix, excl);
        const pose::ClassMoments m = pose::subtract_moments(
            *all_moments, pose::class_moments(f, data.labels, minus(full_pool, kept)));
        const std::vector<pose::LinearModel> models = pose::solve_balanced_ridge(m, lambdas);
        for (const auto& model : models) {
          auto& p = pred[linear_name(model.lambda)];
          p.resize(cv_test.size());
          const std::vector<int> out = linear_predict(model, f, data, test, args.solver.mirror_test);
          for (std::size_t j = 0; j < out.size(); ++j) p[pos[j]] = out[j];
        }
      }
      if (run_pinv || run_lasso) {
        pose::MixOptions mix = args.mix;
        mix.seed = seed;
        const std::vector<std::size_t> train = pose::training_pool(data, mix, excl);
        pose::SolverOptions so = args.solver;
        so.run_lasso = run_lasso;
        const pose::RunResult r = pose::run_src(f, data, train, test, so);
        auto put = [&](const std::string& name, const std::vector<int>& out) {
          auto& p = pred[name];
          p.resize(cv_test.size());
          for (std::size_t j = 0; j < out.size(); ++j) p[pos[j]] = out[j];
        };
        if (run_pinv) put(pinv_name(), r.pinv);
        if (run_lasso) put(lasso_name(), r.lasso);
      }
      std::fprintf(stderr, "  seed %u fold %d/%d: %zu test crops, %.1f s\n", seed, fold + 1, args.folds, test.size(),
                   (monotonic_ms() - t0) / 1000);
    }
    const std::vector<std::size_t> plain(cv_test.begin(), cv_test.begin() + static_cast<long>(cv_plain));
    const std::vector<std::size_t> moved(cv_test.begin() + static_cast<long>(cv_plain), cv_test.end());
    for (auto& [name, p] : pred) {
      slot(cv, name, plain).pred.emplace_back(p.begin(), p.begin() + static_cast<long>(cv_plain));
      if (!moved.empty()) slot(cv_det, name, moved).pred.emplace_back(p.begin() + static_cast<long>(cv_plain), p.end());
    }

    // Dev: trained on every training person (minus the curve's dropped groups).
    std::vector<std::size_t> both = dev;
    both.insert(both.end(), det.begin(), det.end());
    auto put_dev = [&](const std::string& name, const std::vector<int>& out) {
      slot(on_dev, name, dev).pred.emplace_back(out.begin(), out.begin() + static_cast<long>(dev.size()));
      if (!det.empty())
        slot(on_det, name, det).pred.emplace_back(out.begin() + static_cast<long>(dev.size()), out.end());
    };
    const std::vector<int> excl = excluded({});
    if (run_linear) {
      const std::vector<std::size_t> kept = pose::training_pool(data, all_mix, excl);
      const pose::ClassMoments m = dropped.empty()
                                       ? *all_moments
                                       : pose::subtract_moments(
                                             *all_moments, pose::class_moments(f, data.labels, minus(full_pool, kept)));
      for (const auto& model : pose::solve_balanced_ridge(m, lambdas))
        put_dev(linear_name(model.lambda), linear_predict(model, f, data, both, args.solver.mirror_test));
    }
    if (run_pinv || run_lasso) {
      pose::MixOptions mix = args.mix;
      mix.seed = seed;
      pose::SolverOptions so = args.solver;
      so.run_lasso = run_lasso;
      const pose::RunResult r = pose::run_src(f, data, pose::training_pool(data, mix, excl), both, so);
      if (run_pinv) put_dev(pinv_name(), r.pinv);
      if (run_lasso) put_dev(lasso_name(), r.lasso);
    }
  }

  void run(const pose::ClassMoments* all_moments, const std::vector<std::size_t>& full_pool) {
    // Table order: SRC pinv, SRC l1, linear by lambda as given.
    if (run_pinv) order.push_back(pinv_name());
    if (run_lasso) order.push_back(lasso_name());
    if (run_linear)
      for (double l : lambdas) order.push_back(linear_name(l));
    for (int s = 0; s < args.seeds; ++s) run_seed(args.mix.seed + static_cast<unsigned>(s), all_moments, full_pool);
  }
};

bool write_atomically(const std::string& path, const std::string& text, std::string* error) {
  return pose::write_file_atomically(path, std::vector<std::uint8_t>(text.begin(), text.end()), error);
}

void confusion_png(const std::string& dir, const std::string& stem, const std::string& title, const Runs& r) {
  if (r.pred.empty()) return;
  const pose::Confusion c = pose::confusion_matrix(r.truth, r.pred.front());
  std::string error;
  if (!pose::write_confusion_png(c, title, dir + "/" + stem + ".png", &error))
    std::fprintf(stderr, "%s\n", error.c_str());
  std::ofstream(dir + "/" + stem + ".txt") << title << "\n" << pose::confusion_text(c);
}

std::string stem_of(const std::string& name) {
  std::string s;
  for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

constexpr const char* kCvPoseUsage =
    "usage: ubd-offline cv-pose --out DIR [--features LIST] [--classifiers pinv,lasso,linear] [options]\n"
    "  Cross-validation grouped by person over the training sources (N seeds of K folds),\n"
    "  dev figures beside it (annotated boxes; --detector: the detector's matched boxes).\n"
    "  Writes DIR/cv.md (tables), confusion matrices and, with --curve-sources, the learning curve.\n";

int run_cv_pose(int argc, char** argv) {
  PoseArgs args;
  const int status = parse_pose_command(argc, argv, kCvPoseUsage, true, &args);
  if (status >= 0) return status;
  mkdir(args.out.c_str(), 0755);
  const std::vector<std::string> classifiers = args.classifiers.empty() ? std::vector<std::string>{"pinv", "linear"}
                                                                        : args.classifiers;
  const std::vector<double> lambdas = args.lambdas.empty() ? std::vector<double>{0.1} : args.lambdas;
  const std::vector<PoseFeatureSpec> specs = args.features.empty()
                                                 ? std::vector<PoseFeatureSpec>{{PoseFeatureKind::kGmHog, true}}
                                                 : args.features;

  PoseData data;
  std::string error;
  if (!pose::load_pose_data(args.data, &data, &error)) {
    std::fprintf(stderr, "cv-pose: %s\n", error.c_str());
    return 1;
  }
  std::vector<std::size_t> det;
  pose::BoxOffsets offsets;
  if (!args.detector.empty() && !add_detected(args, &data, &det, &offsets, &error)) {
    std::fprintf(stderr, "cv-pose: %s\n", error.c_str());
    return 1;
  }
  std::ostringstream md;
  md << "# Pose classifier cross-validation\n\n"
     << "Training mix: " << pose::mix_name(args.mix)
     << " (the SRC cap; the linear model takes every crop, class-balanced)"
     << (args.data.jitter ? ", jitter " + std::to_string(args.data.jitter) + " copies" : std::string())
     << (args.solver.mirror_test ? ", test-time mirror averaging" : "") << ". " << args.seeds << " seeds x "
     << args.folds << "-fold CV grouped by person; mean ± sd over seeds [95% bootstrap interval of the seed mean].\n";
  if (args.data.jitter) {
    char b[128];
    std::snprintf(b, sizeof(b), "Jitter: shift +-%.3f of the side, scale x[%.3f, %.3f].\n", args.data.jitter_shift,
                  1 - args.data.jitter_scale, 1 + args.data.jitter_scale);
    md << b;
  }
  if (!args.detector.empty()) {
    char b[512];
    std::snprintf(b, sizeof(b),
                  "Detector %s: %d of %d labelled dev people matched (IoU > 0.5); matched box vs annotated square "
                  "(units of its side): dx %.3f ± %.3f, dy %.3f ± %.3f, log scale %.3f ± %.3f.\n",
                  args.detector.c_str(), offsets.matched, offsets.people, offsets.mean_dx, offsets.sd_dx,
                  offsets.mean_dy, offsets.sd_dy, offsets.mean_log_scale, offsets.sd_log_scale);
    md << b;
    std::fprintf(stderr, "%s", b);
  }
  md << "\n";

  struct Best {
    double cv1 = -1;
    std::string feature, name;
  } best;
  for (const PoseFeatureSpec& spec : specs) {
    const double t0 = monotonic_ms();
    Eigen::MatrixXf f;
    if (!pose::crop_features(data.crops, spec, args.data.threads, &f, &error)) {
      std::fprintf(stderr, "cv-pose: %s\n", error.c_str());
      return 1;
    }
    Experiment e(args, data, f);
    e.dev = data.test;
    e.det = det;
    e.lambdas = lambdas;
    e.all_mix = args.mix;
    e.all_mix.per_class = 0;
    for (const std::string& c : classifiers) {
      e.run_pinv |= c == "pinv";
      e.run_lasso |= c == "lasso";
      e.run_linear |= c == "linear";
    }
    std::set<int> gs;
    for (bool moved : {false, true}) {
      for (std::size_t i = 0; i < data.samples.size(); ++i) {
        const pose::PoseSample& s = data.samples[i];
        if (s.mirrored || s.jittered || s.detector_like != moved || !pose::mix_has_source(args.mix, s.source)) continue;
        e.cv_test.push_back(i);
        e.cv_group.push_back(s.group);
        gs.insert(s.group);
      }
      if (!moved) e.cv_plain = e.cv_test.size();
    }
    e.groups.assign(gs.begin(), gs.end());
    const std::vector<std::size_t> full_pool = pose::training_pool(data, e.all_mix);
    pose::ClassMoments all;
    if (e.run_linear) all = pose::class_moments(f, data.labels, full_pool);
    std::fprintf(stderr, "cv-pose %s: %zu CV crops (%zu people), %zu training columns, %zu dev, %zu detected\n",
                 pose_feature_name(spec), e.cv_test.size(), e.groups.size(), full_pool.size(), e.dev.size(),
                 e.det.size());
    e.run(&all, full_pool);

    const std::string fname = std::string(pose_feature_description(spec.kind)) +
                              (spec.multiscale ? " multiscale" : "") + (spec.luv() ? " + LUV" : "");
    md << "## " << fname << " (" << pose_feature_name(spec) << ", " << pose_feature_dims(spec) << " dims)\n\n"
       << "| classifier | CV acc.1 | CV acc.2 | CV detector-like boxes acc.1 | acc.2 | dev acc.1 | dev acc.2 | "
          "dev detected acc.1 | dev detected acc.2 |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& name : e.order) {
      const Summary c = summarise(e.cv[name]), d = summarise(e.on_dev[name]);
      const Summary t = e.on_det.count(name) ? summarise(e.on_det[name]) : Summary{};
      const Summary cd = e.cv_det.count(name) ? summarise(e.cv_det[name]) : Summary{};
      md << "| " << name << " | " << cells(c) << " | " << cells(cd) << " | " << cells(d) << " | " << cells(t) << " |\n";
      std::fprintf(stderr, "%-6s %-44s CV %.3f/%.3f  CVdet %.3f/%.3f  dev %.3f/%.3f  det %.3f/%.3f\n",
                   pose_feature_name(spec), name.c_str(), c.mean1, c.mean2, cd.mean1, cd.mean2, d.mean1, d.mean2,
                   t.mean1, t.mean2);
      if (c.mean1 > best.cv1) best = {c.mean1, pose_feature_name(spec), name};
      if (specs.size() == 1 || args.curve_sources) {
        const std::string stem = std::string(pose_feature_name(spec)) + "_" + stem_of(name);
        confusion_png(args.out, "confusion_cv_" + stem, fname + " / " + name + " / CV (seed 1)", e.cv[name]);
        confusion_png(args.out, "confusion_dev_" + stem, fname + " / " + name + " / dev (seed 1)", e.on_dev[name]);
        if (e.on_det.count(name))
          confusion_png(args.out, "confusion_det_" + stem, fname + " / " + name + " / dev detected (seed 1)",
                        e.on_det[name]);
      }
    }
    md << "\n";
    std::fprintf(stderr, "cv-pose %s done in %.0f s\n", pose_feature_name(spec), (monotonic_ms() - t0) / 1000);

    if (args.curve_sources) {
      // Learning curve: a fraction of the people of one source kind (or of all) kept for
      // training, the CV test crops and the dev people unchanged; first classifier setting.
      md << "### Learning curve (" << pose_feature_name(spec) << ", " << e.order.front()
         << "): fraction of each source's people kept for training\n\n"
         << "| source | people | fraction | CV acc.1 | CV acc.2 | dev acc.1 | dev acc.2 |\n"
         << "|---|---|---|---|---|---|---|\n";
      std::map<std::string, std::vector<int>> kind_groups;
      for (std::size_t j = 0; j < e.cv_plain; ++j) {
        const int g = e.cv_group[j];
        auto& v = kind_groups[kind_of(data.samples[e.cv_test[j]].source)];
        if (v.empty() || v.back() != g) v.push_back(g);
        auto& a = kind_groups["all"];
        if (a.empty() || a.back() != g) a.push_back(g);
      }
      for (auto& [k, v] : kind_groups) {
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
      }
      const std::string first = e.order.front();
      const Summary full_cv = summarise(e.cv[first]), full_dev = summarise(e.on_dev[first]);
      std::vector<plot::Series> s1, s2;
      for (const auto& [kind, kg] : kind_groups) {
        plot::Series a{kind + " CV", {}, {}}, b{kind + " dev", {}, {}}, a2{kind + " CV", {}, {}},
            b2{kind + " dev", {}, {}};
        for (double frac : {0.0, 0.25, 0.5}) {
          // Without the source, half of it, all of it; for all sources together a quarter and a half.
          if (kind == "all" ? frac == 0.0 : frac == 0.25) continue;
          Experiment c(args, data, f);
          c.cv_test = e.cv_test;
          c.cv_group = e.cv_group;
          c.cv_plain = e.cv_plain;
          c.groups = e.groups;
          c.dev = e.dev;
          c.lambdas = {lambdas.front()};
          c.all_mix = e.all_mix;
          c.run_linear = e.run_linear;
          c.run_pinv = !e.run_linear && e.run_pinv;
          std::vector<int> order = kg;
          std::mt19937 rng(4242);
          std::shuffle(order.begin(), order.end(), rng);
          const std::size_t keep = static_cast<std::size_t>(std::lround(frac * order.size()));
          c.dropped.insert(order.begin() + static_cast<long>(keep), order.end());
          std::fprintf(stderr, "curve: %s at %.2f (%zu of %zu people)\n", kind.c_str(), frac, keep, order.size());
          c.run(&all, full_pool);
          const std::string name = c.order.front();
          const Summary cs = summarise(c.cv[name]), ds = summarise(c.on_dev[name]);
          md << "| " << kind << " | " << order.size() << " | " << frac << " | " << cells(cs) << " | " << cells(ds)
             << " |\n";
          a.x.push_back(frac), a.y.push_back(cs.mean1), b.x.push_back(frac), b.y.push_back(ds.mean1);
          a2.x.push_back(frac), a2.y.push_back(cs.mean2), b2.x.push_back(frac), b2.y.push_back(ds.mean2);
        }
        md << "| " << kind << " | " << kg.size() << " | 1 | " << cells(full_cv) << " | " << cells(full_dev) << " |\n";
        a.x.push_back(1), a.y.push_back(full_cv.mean1), b.x.push_back(1), b.y.push_back(full_dev.mean1);
        a2.x.push_back(1), a2.y.push_back(full_cv.mean2), b2.x.push_back(1), b2.y.push_back(full_dev.mean2);
        s1.push_back(a), s1.push_back(b), s2.push_back(a2), s2.push_back(b2);
      }
      md << "\n";
      for (int metric = 1; metric <= 2; ++metric) {
        plot::LineChart chart;
        chart.title = std::string("pose learning curve, ") + pose_feature_name(spec) + ", acc." +
                      std::to_string(metric);
        chart.x_label = "fraction of the source's people used for training (others: all)";
        chart.y_label = "acc." + std::to_string(metric) + " (mean of " + std::to_string(args.seeds) + " seeds)";
        chart.x_min = 0, chart.x_max = 1;
        chart.y_min = metric == 1 ? 0.2 : 0.5, chart.y_max = metric == 1 ? 0.7 : 1.0;
        chart.series = metric == 1 ? s1 : s2;
        if (!plot::write_line_chart(chart, args.out + "/learning_curve_acc" + std::to_string(metric) + ".png", &error))
          std::fprintf(stderr, "cv-pose: %s\n", error.c_str());
      }
    }
  }
  md << "Best by CV acc.1: " << best.feature << ", " << best.name << "\n";
  if (!write_atomically(args.out + "/cv.md", md.str(), &error)) {
    std::fprintf(stderr, "cv-pose: %s\n", error.c_str());
    return 1;
  }
  std::printf("%s", md.str().c_str());
  return 0;
}

}  // namespace

const int kCvPoseRegistered = register_command(
    "cv-pose", "pose model selection: cross-validation grouped by person, dev and detector-box figures", run_cv_pose);

}  // namespace ubd::cli
