#include "models/pose/pose_experiment.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>

#include "engine/pose/crop_resize.h"

namespace ubd::pose {

bool parse_mix(const std::string& text, MixOptions* mix) {
  mix->inria = mix->viper = mix->mit = false;
  mix->towncentre = mix->grid = mix->cuhk = mix->threedpes = false;
  std::stringstream ss(text);
  std::string name;
  while (std::getline(ss, name, '+')) {
    if (name == "inria") mix->inria = true;
    else if (name == "viper") mix->viper = true;
    else if (name == "mit") mix->mit = true;
    else if (name == "peta") mix->towncentre = mix->grid = mix->cuhk = mix->threedpes = true;
    else if (name == "towncentre") mix->towncentre = true;
    else if (name == "grid") mix->grid = true;
    else if (name == "cuhk") mix->cuhk = true;
    else if (name == "3dpes") mix->threedpes = true;
    else return false;
  }
  return mix->inria || mix->viper || mix->mit || mix->towncentre || mix->grid || mix->cuhk || mix->threedpes;
}

std::string mix_name(const MixOptions& mix) {
  std::string s;
  auto add = [&](bool on, const char* n) {
    if (!on) return;
    if (!s.empty()) s += "+";
    s += n;
  };
  add(mix.inria, "inria");
  add(mix.viper, "viper");
  add(mix.mit, "mit");
  if (mix.towncentre && mix.grid && mix.cuhk && mix.threedpes) {
    add(true, "peta");
  } else {
    add(mix.towncentre, "towncentre");
    add(mix.grid, "grid");
    add(mix.cuhk, "cuhk");
    add(mix.threedpes, "3dpes");
  }
  if (mix.mirror) s += " (+mirrors)";
  s += mix.per_class > 0 ? ", <=" + std::to_string(mix.per_class) + "/class" : ", all";
  return s;
}

bool load_pose_data(const DataOptions& o, PoseData* data, std::string* error) {
  std::vector<PoseSample> train, test;
  if (o.tud_root.empty()) {
    if (!read_inria_pose(o.data_root, 0, &train, error)) return false;
    if (!read_viper_pose(o.data_root, max_group(train) + 1, &train, error)) return false;
    if (!read_mit_pose(o.data_root, max_group(train) + 1, &train, error)) return false;
    if (!read_peta_pose(o.data_root, max_group(train) + 1, &train, error)) return false;
    if (!read_pennfudan_dev_pose(o.data_root, max_group(train) + 1, &test, error)) return false;
    data->test_name = "pennfudan-dev";
  } else {
    // The paper's protocol: train on train (+validate), report on test.
    if (!read_tud_split(o.tud_root, TudSplit::kTrain, o.tud_map, 0, &train, error)) return false;
    if (!read_tud_split(o.tud_root, TudSplit::kValidate, o.tud_map, max_group(train) + 1, &train, error)) return false;
    if (!read_tud_split(o.tud_root, TudSplit::kTest, o.tud_map, max_group(train) + 1, &test, error)) return false;
    data->test_name = "tud-test";
  }
  auto move = [](std::vector<PoseSample>& samples, float scale, float dx, float dy) {
    for (PoseSample& s : samples) {
      const float side = s.box.w * scale;
      s.box = Box{s.box.x + (s.box.w - side) / 2 + dx * s.box.w, s.box.y + (s.box.h - side) / 2 + dy * s.box.h, side,
                  side};
    }
  };
  move(train, o.train_scale, o.train_dx, o.train_dy);
  move(test, o.test_scale, o.test_dx, o.test_dy);
  // Jittered copies teach tolerance to how a box sits on the person (the sources place their
  // squares slightly differently than a detector or an annotator would); same group.
  // A moved box must keep most of itself inside the image (crop_resize.h refuses less than half):
  // redrawn a few times, else the sample keeps its box.
  auto inside = [](const PoseSample& s, const Box& b) {
    if (s.image_w <= 0) return true;
    const float w = std::max(0.0f, std::min(b.x + b.w, static_cast<float>(s.image_w)) - std::max(b.x, 0.0f));
    const float h = std::max(0.0f, std::min(b.y + b.h, static_cast<float>(s.image_h)) - std::max(b.y, 0.0f));
    return w * h >= 0.6f * b.w * b.h && b.w >= kMinPoseBoxSide;
  };
  std::mt19937 jitter_rng(o.jitter_seed);
  std::uniform_real_distribution<float> shift(-o.jitter_shift, o.jitter_shift),
      scale(1 - o.jitter_scale, 1 + o.jitter_scale);
  const std::size_t originals = train.size();
  for (int copy = 0; copy < o.jitter; ++copy)
    for (std::size_t i = 0; i < originals; ++i) {
      PoseSample j = train[i];
      for (int attempt = 0; attempt < 10; ++attempt) {
        const float side = train[i].box.w * scale(jitter_rng);
        const Box& b = train[i].box;
        const Box moved{b.x + (b.w - side) / 2 + shift(jitter_rng) * b.w,
                        b.y + (b.h - side) / 2 + shift(jitter_rng) * b.h, side, side};
        if (inside(j, moved)) {
          j.box = moved;
          break;
        }
      }
      j.jittered = true;
      train.push_back(j);
    }
  if (o.det_dx_sd > 0 || o.det_dy_sd > 0 || o.det_log_scale_sd > 0) {
    std::mt19937 det_rng(11);
    std::normal_distribution<float> dx(o.det_dx, o.det_dx_sd), dy(o.det_dy, o.det_dy_sd),
        ls(o.det_log_scale, o.det_log_scale_sd);
    for (std::size_t i = 0; i < originals; ++i) {
      PoseSample j = train[i];
      for (int attempt = 0; attempt < 10; ++attempt) {
        const Box& b = train[i].box;
        const float side = b.w * std::exp(ls(det_rng));
        const float cx = b.x + b.w / 2 + dx(det_rng) * b.w, cy = b.y + b.h / 2 + dy(det_rng) * b.h;
        const Box moved{cx - side / 2, cy - side / 2, side, side};
        if (inside(j, moved)) {
          j.box = moved;
          break;
        }
      }
      j.detector_like = true;
      train.push_back(j);
    }
  }
  for (PoseSample& s : test) s.via_px = o.test_via_px;
  const std::size_t n_train = train.size(), n_test = test.size();
  add_mirrors(&train);
  add_mirrors(&test);
  data->samples = train;
  data->mirror_of.assign(2 * (n_train + n_test), -1);
  for (std::size_t i = 0; i < n_train; ++i) {
    data->mirror_of[i] = static_cast<long>(i + n_train);
    data->mirror_of[i + n_train] = static_cast<long>(i);
  }
  for (std::size_t i = 0; i < 2 * n_test; ++i) {
    const std::size_t at = data->samples.size();
    if (i < n_test) data->test.push_back(at);
    data->mirror_of[at] = static_cast<long>(i < n_test ? at + n_test : at - n_test);
    data->samples.push_back(test[i]);
  }
  data->labels.clear();
  for (const auto& s : data->samples) data->labels.push_back(s.label);
  return make_crops(data->samples, o.threads, &data->crops, error);
}

bool mix_has_source(const MixOptions& mix, PoseSource source) {
  switch (source) {
    case PoseSource::kTud: return true;
    case PoseSource::kInria: return mix.inria;
    case PoseSource::kViper: return mix.viper;
    case PoseSource::kMit: return mix.mit;
    case PoseSource::kTownCentre: return mix.towncentre;
    case PoseSource::kGrid: return mix.grid;
    case PoseSource::kCuhk: return mix.cuhk;
    case PoseSource::k3dpes: return mix.threedpes;
    case PoseSource::kPennFudan: return false;
  }
  return false;
}

std::vector<std::size_t> training_pool(const PoseData& data, const MixOptions& mix,
                                       const std::vector<int>& excluded_groups) {
  const std::set<int> excluded(excluded_groups.begin(), excluded_groups.end());
  // Test samples and their mirrors never train.
  std::set<std::size_t> test(data.test.begin(), data.test.end());
  for (std::size_t i : data.test)
    if (data.mirror_of[i] >= 0) test.insert(static_cast<std::size_t>(data.mirror_of[i]));
  std::vector<std::vector<std::size_t>> by_class(kPoseClassCount);
  for (std::size_t i = 0; i < data.samples.size(); ++i) {
    const PoseSample& s = data.samples[i];
    if (test.count(i) || excluded.count(s.group) || s.detector_like) continue;
    if (s.mirrored && !mix.mirror) continue;
    if (mix_has_source(mix, s.source)) by_class[s.label].push_back(i);
  }
  std::mt19937 rng(mix.seed);
  std::vector<std::size_t> pool;
  for (auto& members : by_class) {
    std::shuffle(members.begin(), members.end(), rng);
    if (mix.per_class > 0 && members.size() > static_cast<std::size_t>(mix.per_class)) members.resize(mix.per_class);
    pool.insert(pool.end(), members.begin(), members.end());
  }
  return pool;
}

Eigen::MatrixXf select_columns(const Eigen::MatrixXf& m, const std::vector<std::size_t>& idx) {
  Eigen::MatrixXf out(m.rows(), static_cast<Eigen::Index>(idx.size()));
  for (std::size_t j = 0; j < idx.size(); ++j)
    out.col(static_cast<Eigen::Index>(j)) = m.col(static_cast<Eigen::Index>(idx[j]));
  return out;
}

void preprocess_columns(Eigen::MatrixXf* m, float power, const Eigen::VectorXf& mean) {
  if (power != 1.0f) *m = m->unaryExpr([power](float v) { return v >= 0 ? std::pow(v, power) : -std::pow(-v, power); });
  if (mean.size() == m->rows()) m->colwise() -= mean;
  for (Eigen::Index j = 0; j < m->cols(); ++j) {
    const float n = m->col(j).norm();
    if (n > 0) m->col(j) /= n;
  }
}

Eigen::VectorXf column_mean(const Eigen::MatrixXf& m, float power, const std::vector<std::size_t>& idx) {
  Eigen::MatrixXf sel = select_columns(m, idx);
  preprocess_columns(&sel, power, Eigen::VectorXf());
  return sel.rowwise().mean();
}

RunResult run_src(const Eigen::MatrixXf& raw, const PoseData& data, const std::vector<std::size_t>& train,
                  const std::vector<std::size_t>& test, const SolverOptions& solver) {
  RunResult r;
  // Only the columns used are preprocessed (the mean is the training columns').
  const Eigen::VectorXf mean = solver.center ? column_mean(raw, solver.power, train) : Eigen::VectorXf();
  std::vector<std::size_t> used = train;
  used.insert(used.end(), test.begin(), test.end());
  const bool mirror = solver.mirror_test;
  if (mirror)
    for (std::size_t i : test) used.push_back(static_cast<std::size_t>(data.mirror_of[i]));
  Eigen::MatrixXf features = select_columns(raw, used);
  preprocess_columns(&features, solver.power, mean);
  std::vector<int> labels;
  for (std::size_t i : used) labels.push_back(data.labels[i]);
  std::vector<std::size_t> train_cols(train.size()), test_cols(test.size());
  for (std::size_t j = 0; j < train.size(); ++j) train_cols[j] = j;
  for (std::size_t j = 0; j < test.size(); ++j) test_cols[j] = train.size() + j;
  if (mirror)
    for (std::size_t j = 0; j < test.size(); ++j) test_cols.push_back(train.size() + test.size() + j);
  const Dictionary dict = build_dictionary(features, labels, train_cols);
  const Eigen::MatrixXf queries = select_columns(features, test_cols);
  for (std::size_t i : test) r.truth.push_back(data.labels[i]);
  const PinvFactors f = pseudoinverse_factors(dict, solver.pinv_rank);
  const std::size_t q = test.size();
  // With test-time mirroring, class k of the query and class mirror(k) of its flipped crop
  // are the same evidence: their scores are added.
  auto decide = [&](const Eigen::MatrixXf& coeffs) {
    std::vector<int> labels_out(q);
    for (std::size_t j = 0; j < q; ++j) {
      SrcDecision d = src_decide(dict, coeffs.col(static_cast<Eigen::Index>(j)).data());
      if (mirror) {
        const SrcDecision m = src_decide(dict, coeffs.col(static_cast<Eigen::Index>(q + j)).data());
        int best = 0;
        for (int k = 0; k < kPoseClassCount; ++k) {
          d.scores[k] += m.scores[mirrored_pose_class(k)];
          if (d.scores[k] > d.scores[best]) best = k;
        }
        d.label = best;
      }
      labels_out[j] = d.label;
    }
    return labels_out;
  };
  r.pinv = decide(solve_pinv(f, queries));
  if (solver.run_lasso) r.lasso = decide(solve_lasso(dict, queries, solver.lasso, solver.threads));
  r.atoms = dict.size();
  r.rank = f.rank();
  return r;
}

}  // namespace ubd::pose
