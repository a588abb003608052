#include "models/cli/pose_args.h"

#include <cstdio>
#include <limits>
#include <type_traits>

#include "engine/cli/number_text.h"
#include "engine/cli/option_reader.h"

namespace ubd::cli {
using pose::DataOptions;
namespace {

// The features named, in order; false at the first name that is not one.
bool parse_features(const std::vector<std::string>& names, std::vector<PoseFeatureSpec>* out) {
  out->clear();
  for (const std::string& name : names) {
    PoseFeatureSpec s;
    if (!parse_pose_feature_name(name.c_str(), &s)) return false;
    out->push_back(s);
  }
  return true;
}

// The readers below take the whole value (engine/cli/number_text.h: "5x" and "" are refused)
// within a range that makes sense for the option, and print one line naming the option and the
// value when it does not read; the ranges are wide, they only keep out what cannot be meant.
constexpr int kMaxCount = 1000000;  // columns, ranks, copies: far beyond any data set here
constexpr double kMaxWeight = 1e6;  // lambdas and ridges, relative or absolute
constexpr int kMaxJitterCopies = 100;
constexpr int kMaxTestViaPx = 4096;
constexpr int kMaxThreads = 256;
constexpr int kMaxBag = 1000;
constexpr int kMaxSeeds = 1000;  // also the most folds

bool int_value(const char* prog, const std::string& opt, const char* v, int lo, int hi, int* out) {
  if (parse_int(v, out, lo, hi)) return true;
  std::fprintf(stderr, "%s: %s needs an integer from %d to %d, got '%s'\n", prog, opt.c_str(), lo, hi, v);
  return false;
}

bool seed_value(const char* prog, const std::string& opt, const char* v, unsigned* out) {
  int seed = 0;
  if (!int_value(prog, opt, v, 0, std::numeric_limits<int>::max(), &seed)) return false;
  *out = static_cast<unsigned>(seed);
  return true;
}

bool number_value(const char* prog, const std::string& opt, const char* v, double lo, double hi, double* out) {
  if (parse_double(v, out, lo, hi)) return true;
  std::fprintf(stderr, "%s: %s needs a number from %g to %g, got '%s'\n", prog, opt.c_str(), lo, hi, v);
  return false;
}

bool float_value(const char* prog, const std::string& opt, const char* v, double lo, double hi, float* out) {
  double d = 0;
  if (!number_value(prog, opt, v, lo, hi, &d)) return false;
  *out = static_cast<float>(d);
  return true;
}

bool parse_list(const char* v, std::vector<int>* out, int lo, int hi) { return parse_int_list(v, out, lo, hi); }
bool parse_list(const char* v, std::vector<double>* out, double lo, double hi) {
  return parse_double_list(v, out, lo, hi);
}

// A comma list of names without empty items, added to what earlier uses of the option gave.
bool append_names(const char* prog, const std::string& opt, const char* v, std::vector<std::string>* out) {
  std::vector<std::string> names;
  if (!parse_name_list(v, &names)) {
    std::fprintf(stderr, "%s: %s needs a comma list without empty items, got '%s'\n", prog, opt.c_str(), v);
    return false;
  }
  out->insert(out->end(), names.begin(), names.end());
  return true;
}

// Comma lists add to what earlier uses of the option gave.
template <typename T>
bool append_list(const char* prog, const std::string& opt, const char* v, T lo, T hi, std::vector<T>* out) {
  std::vector<T> items;
  if (!parse_list(v, &items, lo, hi)) {
    std::fprintf(stderr, "%s: %s needs a comma list of %s from %g to %g, got '%s'\n", prog, opt.c_str(),
                 std::is_integral<T>::value ? "integers" : "numbers", static_cast<double>(lo), static_cast<double>(hi),
                 v);
    return false;
  }
  out->insert(out->end(), items.begin(), items.end());
  return true;
}

// Exactly `n` comma-separated numbers that a float holds.
bool float_tuple(const char* v, std::size_t n, float* const* out) {
  std::vector<double> items;
  if (!parse_double_list(v, &items, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max()) ||
      items.size() != n)
    return false;
  for (std::size_t k = 0; k < n; ++k) *out[k] = static_cast<float>(items[k]);
  return true;
}

}  // namespace

void print_pose_options() {
  std::printf(
      "  --data DIR         data/ directory with pose/, inria_pos/, viper/, mit_pos/, peta/, pennfudan/\n"
      "                     (../shared/data)\n"
      "  --tud ROOT         use TUD Multiview Pedestrians instead: train+validate for training, test for testing\n"
      "  --tud-map LIST     our classes for TUD ids 1..8 (default E,NE,N,NW,W,SW,S,SE)\n"
      "  --mix LIST         training sources joined by '+': inria, viper, mit, peta (= towncentre+grid+cuhk+3dpes)\n"
      "                     (default inria+viper)\n"
      "  --no-mirror        do not add mirrored crops\n"
      "  --per-class N      dictionary columns per class at most, 0 = all (default 400)\n"
      "  --features LIST    comma-separated: hog, a, b, c, d, ms-a, ms-b, ms-c, ms-d\n"
      "  --lambda L         LASSO weight for the homotopy solver (default 0.01)\n"
      "  --max-active K     homotopy stops at K nonzeros (default 150)\n"
      "  --rank R           keep R singular values in the pseudoinverse, 0 = numerical rank (default 0)\n"
      "  --jitter K         add K copies of every training crop with the box shifted/scaled a little\n"
      "  --jitter-shift F   their shift: uniform +-F of the side in x and y (0.06)\n"
      "  --jitter-scale F   their scale: side x uniform [1-F, 1+F] (0.08)\n"
      "  --jitter-seed S    seed of the jitter draws (default 7)\n"
      "  --train-geometry S,DX,DY  scale training squares by S about their centre, shift by DX,DY x side\n"
      "  --test-geometry S,DX,DY   the same for the test boxes (robustness to box placement)\n"
      "  --test-via PX       crop test boxes at most at PX px first, then resample to 64 (resolution check)\n"
      "  --mirror-test      also classify the flipped crop and add the mirrored class scores\n"
      "  --center           subtract the training mean from every feature vector (stored in the blob)\n"
      "  --power P          signed power of every feature value first, e.g. 0.5 (default 1)\n"
      "  --no-lasso         pseudoinverse only\n"
      "  --luv-weight W     weight of the LUV block of the +luv feature sets (default 1)\n"
      "  --ridge L          ridge (collaborative representation) lambda instead of the pseudoinverse's 1/s\n"
      "  --decision RULE    share, balanced, residual, residual-norm (engine/pose/src_scores.h; default share)\n"
      "  --ranks/--ridges/--rules/--caps LIST   sweep-pose grids (comma-separated)\n"
      "  --bag K            sweep-pose: sum the scores of K dictionaries drawn with seeds S..S+K-1\n"
      "  --threads N        worker threads (default 2)\n"
      "  --seed S           seed of the per-class sampling (default 1)\n"
      "  --classifier(s) LIST  pinv, lasso, linear (cv-pose: compared; train-pose: the first is shipped)\n"
      "  --lambdas LIST     linear classifier: relative ridge lambdas (cv-pose grid; train-pose: the first)\n"
      "  --seeds N / --folds K  cv-pose: N seeds of K-fold cross-validation grouped by person (5 / 5;\n"
      "                     K = 0: no cross-validation, dev figures only)\n"
      "  --detector BLOB    also score pose on this detector's boxes matched to the dev people\n"
      "  --det-min-score S  drop detections scoring below S (default: keep all)\n"
      "  --curve-sources    cv-pose: learning curve over the amount of each training source\n"
      "  --cv-detector-like DX,SD,DY,SD,LOGS,SD  cv-pose: also test every CV crop on a box moved like a\n"
      "                     detector's (normal centre offsets in units of the side, log scale: mean, sd)\n"
      "  --pose-model BLOB  eval-pose: evaluate this pose blob through the engine (annotated + detector boxes)\n");
}

bool parse_pose_args(int argc, char** argv, PoseArgs* a) {
  float luv_weight = kPoseDefaultLuvWeight;
  double number = 0;  // a value read before it is checked and stored
  OptionReader args(argv[0], argc, argv);
  while (args.next()) {
    const std::string& opt = args.option();
    const char* v = nullptr;
    if (opt == "--help" || opt == "-h") {
      a->help = true;
    } else if (opt == "--data") {
      v = args.value();
      a->data.data_root = v;
    } else if (opt == "--tud") {
      v = args.value();
      a->data.tud_root = v;
    } else if (opt == "--tud-map") {
      v = args.value();
      if (!pose::parse_tud_class_map(v, &a->data.tud_map)) {
        std::fprintf(stderr, "%s: --tud-map needs 8 class names, got '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--mix") {
      v = args.value();
      const bool mirror = a->mix.mirror;
      if (!pose::parse_mix(v, &a->mix)) {
        std::fprintf(stderr, "%s: unknown mix '%s'\n", argv[0], v);
        return false;
      }
      a->mix.mirror = mirror;
    } else if (opt == "--mixes") {
      v = args.value();
      if (!append_names(argv[0], opt, v, &a->mixes)) return false;
    } else if (opt == "--no-mirror") {
      a->mix.mirror = false;
    } else if (opt == "--per-class") {
      v = args.value();
      if (!int_value(argv[0], opt, v, 0, kMaxCount, &a->mix.per_class)) return false;
    } else if (opt == "--features") {
      v = args.value();
      std::vector<std::string> names;
      if (!append_names(argv[0], opt, v, &names)) return false;
      if (!parse_features(names, &a->features)) {
        std::fprintf(stderr, "%s: bad feature list '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--lambda") {
      v = args.value();
      if (!number_value(argv[0], opt, v, 0, kMaxWeight, &a->solver.lasso.lambda)) return false;
    } else if (opt == "--max-active") {
      v = args.value();
      if (!int_value(argv[0], opt, v, 1, kMaxCount, &a->solver.lasso.max_active)) return false;
    } else if (opt == "--rank") {
      v = args.value();
      if (!int_value(argv[0], opt, v, 0, kMaxCount, &a->solver.pinv_rank)) return false;
    } else if (opt == "--jitter") {
      v = args.value();
      if (!int_value(argv[0], opt, v, 0, kMaxJitterCopies, &a->data.jitter)) return false;
    } else if (opt == "--train-geometry" || opt == "--test-geometry") {
      v = args.value();
      const bool train = opt == "--train-geometry";
      float* g[3] = {train ? &a->data.train_scale : &a->data.test_scale, train ? &a->data.train_dx : &a->data.test_dx,
                     train ? &a->data.train_dy : &a->data.test_dy};
      if (!float_tuple(v, 3, g) || !(*g[0] > 0.25f && *g[0] < 4.0f)) {
        std::fprintf(stderr, "%s: %s needs S,DX,DY with 0.25 < S < 4, got '%s'\n", argv[0], opt.c_str(), v);
        return false;
      }
    } else if (opt == "--test-via") {
      v = args.value();
      if (!int_value(argv[0], opt, v, 0, kMaxTestViaPx, &a->data.test_via_px)) return false;
    } else if (opt == "--mirror-test") {
      a->solver.mirror_test = true;
    } else if (opt == "--center") {
      a->solver.center = true;
    } else if (opt == "--power") {
      v = args.value();
      // Signed power of every feature: 0 would make them all +-1, and beyond 10 nothing is left.
      if (!float_value(argv[0], opt, v, 0.01, 10, &a->solver.power)) return false;
    } else if (opt == "--no-lasso") {
      a->solver.run_lasso = false;
    } else if (opt == "--threads") {
      v = args.value();
      if (!int_value(argv[0], opt, v, 1, kMaxThreads, &a->solver.threads)) return false;
      a->data.threads = a->solver.threads;
    } else if (opt == "--seed") {
      v = args.value();
      if (!seed_value(argv[0], opt, v, &a->mix.seed)) return false;
    } else if (opt == "--out") {
      v = args.value();
      a->out = v;
    } else if (opt == "--curve") {
      v = args.value();
      a->curve = v;
      PoseFeatureSpec s;
      if (!parse_pose_feature_name(v, &s)) {
        std::fprintf(stderr, "%s: unknown feature set '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--luv-weight") {
      v = args.value();
      if (!parse_double(v, &number, 0, 1e6) || !(number > 0 && number < 1e6)) {
        std::fprintf(stderr, "%s: --luv-weight must be in (0, 1e6), got '%s'\n", argv[0], v);
        return false;
      }
      luv_weight = static_cast<float>(number);
    } else if (opt == "--bag") {
      v = args.value();
      if (!int_value(argv[0], opt, v, 1, kMaxBag, &a->bag)) return false;
    } else if (opt == "--ridge") {
      v = args.value();
      if (!number_value(argv[0], opt, v, 0, kMaxWeight, &a->solver.ridge)) return false;
    } else if (opt == "--decision") {
      v = args.value();
      if (!parse_pose_decision(v, &a->solver.decision)) {
        std::fprintf(stderr, "%s: unknown decision rule '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--ranks" || opt == "--caps") {
      v = args.value();
      if (!append_list(argv[0], opt, v, 0, kMaxCount, opt == "--ranks" ? &a->ranks : &a->caps)) return false;
    } else if (opt == "--ridges") {
      v = args.value();
      if (!append_list(argv[0], opt, v, 0.0, kMaxWeight, &a->ridges)) return false;
    } else if (opt == "--rules") {
      v = args.value();
      std::vector<std::string> names;
      if (!append_names(argv[0], opt, v, &names)) return false;
      for (const std::string& item : names) {
        PoseDecision d;
        if (!parse_pose_decision(item.c_str(), &d)) {
          std::fprintf(stderr, "%s: unknown decision rule '%s'\n", argv[0], item.c_str());
          return false;
        }
        a->rules.push_back(d);
      }
    } else if (opt == "--classifiers" || opt == "--classifier") {
      v = args.value();
      const std::size_t before = a->classifiers.size();
      if (!append_names(argv[0], opt, v, &a->classifiers)) return false;
      for (std::size_t c = before; c < a->classifiers.size(); ++c) {
        const std::string& item = a->classifiers[c];
        if (item != "pinv" && item != "lasso" && item != "linear") {
          std::fprintf(stderr, "%s: unknown classifier '%s' (pinv, lasso, linear)\n", argv[0], item.c_str());
          return false;
        }
      }
    } else if (opt == "--lambdas") {
      v = args.value();
      if (!append_list(argv[0], opt, v, 0.0, kMaxWeight, &a->lambdas)) return false;
    } else if (opt == "--seeds") {
      v = args.value();
      if (!int_value(argv[0], opt, v, 1, kMaxSeeds, &a->seeds)) return false;
    } else if (opt == "--folds") {
      v = args.value();
      // 0: dev figures only; one fold would train and test on nothing.
      if (!int_value(argv[0], opt, v, 0, kMaxSeeds, &a->folds)) return false;
      if (a->folds == 1) {
        std::fprintf(stderr, "%s: --folds needs 0 (no cross-validation) or at least 2, got '%s'\n", argv[0], v);
        return false;
      }
    } else if (opt == "--detector") {
      v = args.value();
      a->detector = v;
    } else if (opt == "--det-min-score") {
      v = args.value();
      if (!float_value(argv[0], opt, v, -1e30, 1e30, &a->det_min_score)) return false;
    } else if (opt == "--cv-detector-like") {
      v = args.value();
      DataOptions& d = a->data;
      float* const fields[6] = {&d.det_dx,    &d.det_dx_sd,     &d.det_dy,
                                &d.det_dy_sd, &d.det_log_scale, &d.det_log_scale_sd};
      if (!float_tuple(v, 6, fields) || d.det_dx_sd < 0 || d.det_dy_sd < 0 || d.det_log_scale_sd < 0) {
        std::fprintf(stderr, "%s: --cv-detector-like needs DX,SD,DY,SD,LOGS,SD with every SD >= 0, got '%s'\n", argv[0],
                     v);
        return false;
      }
    } else if (opt == "--curve-sources") {
      a->curve_sources = true;
    } else if (opt == "--pose-model") {
      v = args.value();
      a->pose_model = v;
    } else if (opt == "--jitter-seed") {
      v = args.value();
      if (!seed_value(argv[0], opt, v, &a->data.jitter_seed)) return false;
    } else if (opt == "--jitter-shift" || opt == "--jitter-scale") {
      v = args.value();
      if (!parse_double(v, &number, 0, 0.5) || !(number < 0.5)) {
        std::fprintf(stderr, "%s: %s must be in [0, 0.5), got '%s'\n", argv[0], opt.c_str(), v);
        return false;
      }
      (opt == "--jitter-shift" ? a->data.jitter_shift : a->data.jitter_scale) = static_cast<float>(number);
    } else if (opt == "--montage") {
      a->montage = true;
    } else {
      std::fprintf(stderr, "%s: unknown option %s\n", argv[0], opt.c_str());
      return false;
    }
  }
  for (PoseFeatureSpec& f : a->features)
    if (f.luv()) f.luv_weight = luv_weight;
  return true;
}

int parse_pose_command(int argc, char** argv, const char* usage, bool out_required, PoseArgs* args) {
  if (!parse_pose_args(argc, argv, args)) return 2;
  if (!args->help && !(out_required && args->out.empty())) return -1;
  std::printf("%s", usage);
  print_pose_options();
  return args->help ? 0 : 2;
}

}  // namespace ubd::cli
