#include "models/importer/toolbox_importer.h"

#include <cmath>
#include <limits>

#include "engine/channels/channel_config.h"
#include "models/importer/mat_struct.h"

namespace ubd {
namespace {

using detector_blob::DetectorParams;
using detector_blob::FeatureRef;

// Reads fields below the `detector` struct, collecting the first error.
class Fields {
 public:
  Fields(const matvar_t* root, std::string* error) : root_(root), error_(error) {}

  bool ok() const { return ok_; }
  bool fail(const std::string& message) {
    if (ok_) *error_ = message;
    ok_ = false;
    return false;
  }
  bool present(const std::string& path) const { return mat::field(root_, path) != nullptr; }

  std::vector<double> array(const std::string& path, std::size_t expected = 0) {
    std::vector<double> v;
    const matvar_t* f = mat::field(root_, path);
    if (f == nullptr) {
      fail("detector." + path + " is missing");
    } else if (!mat::numbers(f, &v)) {
      fail("detector." + path + " is not a real numeric array");
    } else if (expected != 0 && v.size() != expected) {
      fail("detector." + path + " has " + std::to_string(v.size()) + " elements, expected " + std::to_string(expected));
      v.clear();
    }
    if (expected != 0 && v.size() != expected) v.assign(expected, 0.0);
    return v;
  }
  double number(const std::string& path) { return array(path, 1)[0]; }
  // A numeric field that may be absent or empty (the toolbox's "[] = default").
  double number_or(const std::string& path, double fallback) {
    const matvar_t* f = mat::field(root_, path);
    std::vector<double> v;
    if (f == nullptr || !mat::numbers(f, &v) || v.empty()) return fallback;
    return v[0];
  }
  int integer(const std::string& path) {
    const double d = number(path);
    if (d != std::floor(d) || std::fabs(d) > 1e6) fail("detector." + path + " is not an integer");
    return ok_ ? static_cast<int>(d) : 0;
  }
  std::string string(const std::string& path) {
    std::string s;
    if (!mat::text(mat::field(root_, path), &s)) fail("detector." + path + " is missing or not text");
    return s;
  }
  // The number of elements of an optional field (0 when absent).
  std::size_t count(const std::string& path) const { return mat::element_count(mat::field(root_, path)); }

 private:
  const matvar_t* root_;
  std::string* error_;
  bool ok_ = true;
};

bool read_channels(Fields& f, DetectorParams* p) {
  const std::string chns = "opts.pPyramid.pChns.";
  p->shrink = f.integer(chns + "shrink");
  if (f.integer(chns + "pColor.enabled")) {
    const std::string space = f.string(chns + "pColor.colorSpace");
    if (space == "luv") p->color_mode = static_cast<int>(ColorMode::kLuv);
    else if (space == "gray") p->color_mode = static_cast<int>(ColorMode::kGray);
    else return f.fail("colour space '" + space + "' is not supported (luv or gray)");
    p->pre_smooth_radius = f.integer(chns + "pColor.smooth");
  } else {
    p->color_mode = static_cast<int>(ColorMode::kNone);
    p->pre_smooth_radius = 0;
  }
  p->grad_mag = f.integer(chns + "pGradMag.enabled") != 0;
  p->norm_radius = f.integer(chns + "pGradMag.normRad");
  p->norm_const = static_cast<float>(f.number(chns + "pGradMag.normConst"));
  if (f.integer(chns + "pGradMag.colorChn") != 0)
    return f.fail("pGradMag.colorChn != 0 (gradient of one colour channel) is not supported");
  if (f.integer(chns + "pGradMag.full") != 0) return f.fail("pGradMag.full (orientations over 2*pi) is not supported");
  if (f.integer(chns + "pGradHist.enabled")) {
    p->orient_bins = f.integer(chns + "pGradHist.nOrients");
    const double bin = f.number_or(chns + "pGradHist.binSize", p->shrink);
    if (bin != p->shrink) return f.fail("pGradHist.binSize != shrink is not supported");
    if (f.integer(chns + "pGradHist.softBin") != 0) return f.fail("pGradHist.softBin != 0 is not supported");
    if (f.integer(chns + "pGradHist.useHog") != 0) return f.fail("pGradHist.useHog is not supported");
  } else {
    p->orient_bins = 0;
  }
  if (f.count(chns + "pCustom") != 0) return f.fail("custom channels (pChns.pCustom) are not supported");
  p->lbp = 0;
  return f.ok();
}

bool read_pyramid(Fields& f, DetectorParams* p) {
  const std::string pyr = "opts.pPyramid.";
  p->per_octave = f.integer(pyr + "nPerOct");
  p->octave_up = f.integer(pyr + "nOctUp");
  p->approx = f.integer(pyr + "nApprox");
  p->post_smooth_radius = f.integer(pyr + "smooth");
  // One lambda per channel type, in the toolbox's order: colour, magnitude, histograms.
  const std::vector<double> lambdas = f.array(pyr + "lambdas");
  const int types = (p->color_mode ? 1 : 0) + (p->grad_mag ? 1 : 0) + (p->orient_bins ? 1 : 0);
  if (f.ok() && static_cast<int>(lambdas.size()) != types)
    return f.fail("pPyramid.lambdas has " + std::to_string(lambdas.size()) + " values for " + std::to_string(types) +
                  " channel types");
  std::size_t next = 0;
  if (p->color_mode && next < lambdas.size()) p->lambda_color = static_cast<float>(lambdas[next++]);
  if (p->grad_mag && next < lambdas.size()) p->lambda_magnitude = static_cast<float>(lambdas[next++]);
  if (p->orient_bins && next < lambdas.size()) p->lambda_histogram = static_cast<float>(lambdas[next++]);
  p->lambda_lbp = p->lambda_histogram;
  const std::vector<double> pad = f.array(pyr + "pad", 2);
  p->pad_h = static_cast<int>(pad[0]);
  p->pad_w = static_cast<int>(pad[1]);
  const std::vector<double> min_ds = f.array(pyr + "minDs", 2);
  p->min_h = static_cast<int>(min_ds[0]);
  p->min_w = static_cast<int>(min_ds[1]);
  if (f.present(pyr + "concat") && f.integer(pyr + "concat") != 1)
    return f.fail("pPyramid.concat = 0 (separate channel types) is not supported");
  return f.ok();
}

bool read_window_and_nms(Fields& f, DetectorParams* p, double* casc_thr) {
  const std::vector<double> ds = f.array("opts.modelDs", 2), pad = f.array("opts.modelDsPad", 2);
  // modelDs may be fractional in other toolbox models (e.g. 50 x 20.5); windows are whole pixels.
  p->model_h = static_cast<int>(std::lround(ds[0]));
  p->model_w = static_cast<int>(std::lround(ds[1]));
  if (ds[0] != p->model_h || ds[1] != p->model_w) return f.fail("opts.modelDs is not a whole number of pixels");
  p->padded_h = static_cast<int>(pad[0]);
  p->padded_w = static_cast<int>(pad[1]);
  p->stride = f.integer("opts.stride");
  *casc_thr = f.number("opts.cascThr");

  p->nms_score_threshold = -std::numeric_limits<float>::infinity();
  if (!f.present("opts.pNms")) {
    p->nms_type = static_cast<int>(detector_blob::NmsType::kNone);
    return f.ok();
  }
  const std::string type = f.present("opts.pNms.type") ? f.string("opts.pNms.type") : "max";
  if (type == "none") p->nms_type = static_cast<int>(detector_blob::NmsType::kNone);
  else if (type == "maxg") p->nms_type = static_cast<int>(detector_blob::NmsType::kGreedyMax);
  else return f.fail("NMS type '" + type + "' is not supported (maxg or none)");
  p->nms_overlap = static_cast<float>(f.number_or("opts.pNms.overlap", 0.5));
  const std::string dnm = f.present("opts.pNms.ovrDnm") ? f.string("opts.pNms.ovrDnm") : "union";
  if (dnm == "min") p->nms_overlap_kind = static_cast<int>(detector_blob::NmsOverlap::kMin);
  else if (dnm == "union") p->nms_overlap_kind = static_cast<int>(detector_blob::NmsOverlap::kUnion);
  else return f.fail("pNms.ovrDnm '" + dnm + "' is not supported");
  p->nms_score_threshold = static_cast<float>(f.number_or("opts.pNms.thr", -INFINITY));
  if (f.count("opts.pNms.resize") != 0) return f.fail("pNms.resize is not supported");
  if (f.present("opts.pNms.maxn") && std::isfinite(f.number_or("opts.pNms.maxn", INFINITY)))
    return f.fail("pNms.maxn (split NMS) is not supported");
  return f.ok();
}

// Complete depth-2 tree in the toolbox's layout: 1-based children 2, 4, 6 at nodes 1..3.
bool is_complete_depth2(const std::vector<double>& child, std::size_t base, int k) {
  if (k != 7) return false;
  const double expected[7] = {2, 4, 6, 0, 0, 0, 0};
  for (int n = 0; n < 7; ++n)
    if (child[base + n] != expected[n]) return false;
  return true;
}

bool read_trees(Fields& f, const DetectorParams& p, double casc_thr, DetectorModelData* out, ToolboxImportReport* r) {
  std::vector<double> fids = f.array("clf.fids"), thrs = f.array("clf.thrs"), child = f.array("clf.child"),
                      hs = f.array("clf.hs");
  if (!f.ok()) return false;
  // K x T column-major: K nodes per tree = the number of rows.
  const std::size_t total = fids.size();
  if (thrs.size() != total || child.size() != total || hs.size() != total || total == 0)
    return f.fail("clf.fids/thrs/child/hs differ in size or are empty");
  const int k = r->nodes_per_tree;
  if (k <= 0 || total % static_cast<std::size_t>(k) != 0) return f.fail("clf arrays are not K x T");
  const int trees = static_cast<int>(total / static_cast<std::size_t>(k));
  r->trees = trees;

  const int bh = p.padded_h / p.shrink, bw = p.padded_w / p.shrink;
  const int channels = (p.color_mode == 1 ? 3 : p.color_mode == 2 ? 1 : 0) + p.grad_mag + p.orient_bins;
  bool all_depth2 = true;
  out->features.assign(total, FeatureRef{0, 0, 0, 0});
  out->thresholds.assign(total, 0.f);
  out->children.assign(total, 0);
  out->values.assign(total, 0.f);
  out->stage_thresholds.assign(static_cast<std::size_t>(trees), static_cast<float>(casc_thr));
  for (int t = 0; t < trees; ++t) {
    const std::size_t base = static_cast<std::size_t>(t) * k;
    all_depth2 = all_depth2 && is_complete_depth2(child, base, k);
    for (int n = 0; n < k; ++n) {
      const std::size_t i = base + n;
      out->values[i] = static_cast<float>(hs[i]);
      if (child[i] == 0) continue;
      // Toolbox child: 1-based index of the left child within the tree (right = left + 1).
      out->children[i] = static_cast<std::uint32_t>(child[i] - 1);
      out->thresholds[i] = static_cast<float>(thrs[i]);
      const long id = static_cast<long>(fids[i]);
      const int c = static_cast<int>(id / (bh * bw));
      const int x = static_cast<int>(id % (bh * bw) / bh);
      const int y = static_cast<int>(id % bh);
      if (id < 0 || c >= channels)
        return f.fail("tree " + std::to_string(t) + " node " + std::to_string(n) + ": feature id " +
                      std::to_string(id) + " outside the " + std::to_string(channels) + "-channel window");
      out->features[i] = FeatureRef{static_cast<std::uint16_t>(c), static_cast<std::uint16_t>(y),
                                    static_cast<std::uint16_t>(x), 0};
    }
  }
  r->depth = all_depth2 ? 2 : 0;
  return f.ok();
}

}  // namespace

bool import_toolbox_detector(const std::string& mat_path, DetectorModelData* out, ToolboxImportReport* report,
                             std::string* error) {
  mat::MatFile file;
  if (!file.open(mat_path, "detector", error)) return false;
  const matvar_t* root = file.root();
  if (root->class_type != MAT_C_STRUCT) {
    *error = mat_path + ": 'detector' is not a struct";
    return false;
  }
  Fields f(root, error);
  DetectorParams p = default_detector_params();
  double casc_thr = 0;
  ToolboxImportReport r;
  const matvar_t* fids = mat::field(root, "clf.fids");
  if (fids == nullptr || fids->rank != 2) {
    *error = mat_path + ": detector.clf.fids missing or not a K x T matrix";
    return false;
  }
  r.nodes_per_tree = static_cast<int>(fids->dims[0]);
  if (f.present("opts.name")) r.name = f.string("opts.name");
  if (!read_channels(f, &p) || !read_pyramid(f, &p) || !read_window_and_nms(f, &p, &casc_thr) ||
      !read_trees(f, p, casc_thr, out, &r)) {
    *error = mat_path + ": " + *error;
    return false;
  }
  p.tree_count = r.trees;
  p.nodes_per_tree = r.nodes_per_tree;
  p.tree_depth = r.depth;
  out->params = p;
  if (report) *report = r;
  return true;
}

}  // namespace ubd
