// `ubd-offline bundle --member BLOB[:a,b,c[:scale,offset]] [--label NAME] ... [--calibrate-neg DIR] --out OUT.ubm`:
// several detector blobs -> one detector bundle (engine/detect/bundle_format.h), scanned over
// one pyramid. With --calibrate-neg (and --calibrate-street) the score calibration is chosen on
// person-free training negatives and street frames clear of their person masks (never on
// evaluation images): models/eval/fppi_calibration.h says how.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "engine/cli/command.h"
#include "engine/cli/input_file.h"
#include "engine/cli/option_reader.h"
#include "engine/cli/output_file.h"
#include "engine/detect/detector.h"
#include "engine/detect/nms.h"
#include "engine/cli/progress.h"
#include "engine/cli/number_text.h"
#include "models/eval/detector_runner.h"
#include "models/eval/fppi_calibration.h"
#include "models/format/blob_writer.h"
#include "models/format/bundle_blob.h"
#include "models/trainer/image_folder.h"
#include "models/trainer/street_negatives.h"

namespace {

constexpr const char* kUsage =
    "usage: ubd-offline bundle --member BLOB[:a,b,c[:scale,offset]] [--label NAME] ... --out OUT.ubm [options]\n"
    "  --member   a detector blob (1 to 4 members; the first is the calibration reference). Its boxes\n"
    "             map to the upper-body square: side = a*h, top = y + b*h, centre x = cx + c*w\n"
    "             (default 1,0,0: the member's windows are the square); its scores become\n"
    "             score*scale + offset (default 1,0)\n"
    "  --label    names the preceding member's own box in `ubd detect --json` (e.g. full_body)\n"
    "  --calibrate-neg DIR  choose every non-reference member's scale,offset so that the members'\n"
    "             false-positives-per-image curves on the person-free images in DIR coincide\n"
    "             at two FPPI points (training negatives, never the evaluation set)\n"
    "  --calibrate-street DIR  also street frames with person masks (DIR/frames, DIR/person_masks;\n"
    "             shared/data/camvid): their detections clear of the mask dilated by 8 px count as\n"
    "             false positives, and the frames as images\n"
    "  --fppi HI,LO         the two FPPI points (default: 1,0.1 when every member's curve reaches\n"
    "             1.25 x FPPI 1 on DIR, else the first of 0.5,0.05  0.2,0.02  0.1,0.01  0.05,0.005 that does)\n"
    "  --max-images N       use the first N images of DIR (sorted by name), and N street frames\n"
    "  --agree IOU,WEIGHT   agreement fusion (engine/detect/bundle_fusion.h): each member's own NMS,\n"
    "             then a later member's box overlapping an earlier member's by IoU >= IOU adds\n"
    "             WEIGHT x its score to it and is dropped (default: union, one NMS over all windows)\n"
    "  --box-vote           with --agree: the dropped box also pulls the kept one toward it, weighted\n"
    "             by the scores (box voting, bundle_fusion.h)\n"
    "  --member-vote IOU    with --agree: each member's NMS moves a kept box to the score-weighted\n"
    "             average of itself and the boxes it suppressed that overlap it by IoU >= IOU\n"
    "             (box voting inside a member, engine/detect/nms.h; default off)\n"
    "  --out      the bundle blob to write\n"
    "Members must agree on channels and pyramid scales; pads and windows may differ.\n"
    "example: ubd-offline bundle --member ubd_upperbody_b.ubm --member acfinria.ubm:0.415,0.003,0.002 \\\n"
    "           --label full_body --calibrate-neg ../shared/data/negatives --out ub_plus_acf.ubm\n";

constexpr int kCalibrationMaxCandidates = 1 << 18;
constexpr int kStreetMaskMargin = 8;  // px, the trainer's default (TrainerConfig::street_mask_margin)

struct MemberArg {
  std::string path;
  ubd::BundleMemberSpec spec;
  bool explicit_calibration = false;
};

// A comma list of finite numbers that a float holds: the bundle stores its mappings and fusion
// parameters as floats.
bool parse_floats(const std::string& text, std::vector<float>* out) {
  std::vector<double> values;
  out->clear();
  if (!ubd::cli::parse_double_list(text, &values, -std::numeric_limits<float>::max(),
                                   std::numeric_limits<float>::max()))
    return false;
  for (double v : values) out->push_back(static_cast<float>(v));
  return true;
}

// BLOB[:a,b,c[:scale,offset]], read from the right so that paths may hold colons.
bool parse_member(const std::string& arg, MemberArg* m, std::string* error) {
  std::string path = arg;
  std::vector<float> last, before;
  const std::size_t c1 = arg.rfind(':');
  if (c1 != std::string::npos && parse_floats(arg.substr(c1 + 1), &last)) {
    const std::size_t c0 = c1 == 0 ? std::string::npos : arg.rfind(':', c1 - 1);
    if (last.size() == 2 && c0 != std::string::npos && parse_floats(arg.substr(c0 + 1, c1 - c0 - 1), &before) &&
        before.size() == 3) {
      path = arg.substr(0, c0);
      m->spec.side_per_h = before[0], m->spec.top_per_h = before[1], m->spec.dx_per_w = before[2];
      m->spec.score_scale = last[0], m->spec.score_offset = last[1];
      m->explicit_calibration = true;
    } else if (last.size() == 3) {
      path = arg.substr(0, c1);
      m->spec.side_per_h = last[0], m->spec.top_per_h = last[1], m->spec.dx_per_w = last[2];
    } else {
      *error = "--member " + arg + ": expected BLOB[:a,b,c[:scale,offset]]";
      return false;
    }
  }
  m->path = path;
  return ubd::cli::read_whole_file(path, &m->spec.blob, error, "member blob");
}

// Every member's false-positive scores on the negatives, member by member: the uncalibrated
// bundle runs once per image (one pyramid, as at run time) without NMS, and each member's
// windows get the bundle's NMS among themselves only, as if it ran alone. Images from
// `first_street` on are the frames of `masks`: there only boxes (the member's own) clear of the
// frame's dilated person mask are false positives.
bool member_false_positives(const std::vector<std::uint8_t>& bundle_bytes, const std::vector<std::string>& images,
                            std::size_t first_street, const ubd::train::StreetMasks& masks,
                            std::vector<std::vector<float>>* scores, std::string* error) {
  ubd::eval::DetectorRunner runner;
  if (!runner.open_bytes(bundle_bytes, error)) return false;
  const ubd::DetectorModel& model = runner.model();
  std::vector<cv::Mat> frames(images.size());
  for (std::size_t i = 0; i < images.size(); ++i)
    if (!ubd::train::load_bgr(images[i], &frames[i], error)) return false;
  ubd::DetectorLimits limits;
  limits.max_candidates = kCalibrationMaxCandidates;
  if (!runner.init_for(frames, limits, error)) return false;
  scores->assign(static_cast<std::size_t>(model.member_count()), {});
  ubd::DetectOptions raw;
  raw.nms = false;
  std::vector<ubd::Candidate> mine;
  std::vector<std::uint8_t> suppressed;
  std::vector<ubd::Detection> found;
  ubd::Progress progress("calibration negatives", images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (!runner.detect(frames[i], raw, &found, error)) {
      *error = images[i] + ": " + *error;
      return false;
    }
    for (int m = 0; m < model.member_count(); ++m) {
      mine.clear();
      for (std::size_t j = 0; j < found.size(); ++j)
        if (found[j].member == m) mine.push_back(ubd::Candidate{found[j], static_cast<std::uint64_t>(j)});
      suppressed.assign(mine.size(), 0);
      const int kept = ubd::non_max_suppression(mine.data(), static_cast<int>(mine.size()), model.nms_params(),
                                                suppressed.data());
      for (int j = 0; j < kept; ++j)
        if (i < first_street || masks.clear(i - first_street, mine[j].detection.source))
          (*scores)[static_cast<std::size_t>(m)].push_back(mine[j].detection.score);
    }
    progress.tick();
  }
  progress.done();
  return true;
}

// Person-free training negatives are the ones the members were bootstrapped on, so they pass
// few windows: a member may never reach FPPI 1 there. The automatic choice takes the highest
// standard point every member reaches with a margin (its score then is not the lowest one
// the cascade lets through), and the point a decade below it.
constexpr double kAutoFppi[] = {1, 0.5, 0.2, 0.1, 0.05};
constexpr double kAutoMargin = 1.25;
constexpr int kMinDetectionsAtLowPoint = 5;

bool choose_fppi(const std::vector<std::vector<float>>& scores, int images, double* hi, double* lo,
                 std::string* error) {
  std::size_t fewest = scores.empty() ? 0 : scores[0].size();
  for (const auto& s : scores) fewest = std::min(fewest, s.size());
  for (double f : kAutoFppi) {
    if (static_cast<double>(fewest) >= kAutoMargin * f * images && f / 10 * images >= kMinDetectionsAtLowPoint) {
      *hi = f, *lo = f / 10;
      return true;
    }
  }
  *error = "a member has only " + std::to_string(fewest) + " false positives on " + std::to_string(images) +
           " negatives: too few for two FPPI points (use more negative images or give --fppi)";
  return false;
}

bool calibrate(std::vector<MemberArg>* members, const std::string& dir, const std::string& street_dir, int max_images,
               double fppi_hi, double fppi_lo, const ubd::BundleSpec& base, std::string* error) {
  std::vector<std::string> images;
  if (!ubd::train::list_images(dir, &images, error)) return false;
  if (max_images > 0 && images.size() > static_cast<std::size_t>(max_images)) images.resize(max_images);
  const std::size_t first_street = images.size();
  ubd::train::StreetMasks masks;
  if (!street_dir.empty()) {
    std::vector<std::string> frames;
    if (!masks.load(street_dir, max_images, kStreetMaskMargin, &frames, error)) return false;
    images.insert(images.end(), frames.begin(), frames.end());
  }
  // Measured with every member uncalibrated; the reference's own calibration is applied after.
  ubd::BundleSpec raw = base;
  for (ubd::BundleMemberSpec& m : raw.members) m.score_scale = 1, m.score_offset = 0;
  const std::vector<std::uint8_t> bytes = ubd::build_bundle_blob(raw, error);
  if (bytes.empty()) {
    for (std::size_t m = 0; m < members->size(); ++m)
      *error += (m ? ", " : " (members: ") + std::to_string(m) + " = " + (*members)[m].path;
    *error += ")";
    return false;
  }
  std::vector<std::vector<float>> scores;
  if (!member_false_positives(bytes, images, first_street, masks, &scores, error)) return false;
  const int n = static_cast<int>(images.size());
  if (fppi_hi <= 0 && !choose_fppi(scores, n, &fppi_hi, &fppi_lo, error)) return false;
  if (street_dir.empty())
    std::printf("calibration on %d person-free images in %s, FPPI points %g and %g:\n", n, dir.c_str(), fppi_hi,
                fppi_lo);
  else
    std::printf("calibration on %zu person-free images in %s and %zu street frames in %s, FPPI points %g and %g:\n",
                first_street, dir.c_str(), images.size() - first_street, street_dir.c_str(), fppi_hi, fppi_lo);
  std::vector<double> hi(members->size()), lo(members->size());
  for (std::size_t m = 0; m < members->size(); ++m) {
    std::string why;
    if (!ubd::eval::score_at_fppi(scores[m], n, fppi_hi, &hi[m], &why) ||
        !ubd::eval::score_at_fppi(scores[m], n, fppi_lo, &lo[m], &why)) {
      *error = "member " + std::to_string(m) + " (" + (*members)[m].path + "): " + why;
      return false;
    }
  }
  const ubd::BundleMemberSpec& ref = (*members)[0].spec;
  const double ref_hi = hi[0] * ref.score_scale + ref.score_offset, ref_lo = lo[0] * ref.score_scale + ref.score_offset;
  for (std::size_t m = 0; m < members->size(); ++m) {
    ubd::BundleMemberSpec& spec = (*members)[m].spec;
    if (m > 0) {
      double scale = 1, offset = 0;
      std::string why;
      if (!ubd::eval::affine_through(ref_hi, ref_lo, hi[m], lo[m], &scale, &offset, &why)) {
        *error = "member " + std::to_string(m) + " (" + (*members)[m].path + "): " + why;
        return false;
      }
      spec.score_scale = static_cast<float>(scale);
      spec.score_offset = static_cast<float>(offset);
    }
    std::printf(
        "  member %zu %-24s %6zu false positives; raw score at FPPI %g: %9.4f, at %g: %9.4f"
        " -> scale %.6g offset %.6g%s\n",
        m, (*members)[m].path.c_str(), scores[m].size(), fppi_hi, hi[m], fppi_lo, lo[m],
        static_cast<double>(spec.score_scale), static_cast<double>(spec.score_offset), m == 0 ? " (reference)" : "");
  }
  return true;
}

int run_bundle(int argc, char** argv) {
  std::vector<MemberArg> members;
  std::string out, neg_dir, street_dir;
  double fppi_hi = 0, fppi_lo = 0;  // 0: chosen from the negatives (choose_fppi)
  int max_images = 0;
  float agree_iou = 0, agree_weight = 0;  // 0: union fusion
  bool box_vote = false;
  float member_vote_iou = 0;  // 0: off
  std::string error;
  ubd::cli::OptionReader args("ubd-offline bundle", argc, argv, kUsage);
  while (args.next()) {
    const std::string& a = args.option();
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--member") {
      MemberArg m;
      if (!parse_member(args.value(), &m, &error)) {
        std::fprintf(stderr, "ubd-offline bundle: %s\n", error.c_str());
        return error.rfind("cannot read", 0) == 0 ? 1 : 2;
      }
      members.push_back(std::move(m));
    } else if (a == "--label") {
      if (members.empty()) {
        std::fprintf(stderr, "ubd-offline bundle: --label names the preceding --member\n");
        return 2;
      }
      members.back().spec.label = args.value();
    } else if (a == "--calibrate-neg") {
      neg_dir = args.value();
    } else if (a == "--calibrate-street") {
      street_dir = args.value();
    } else if (a == "--fppi") {
      std::vector<double> v;
      const char* text = args.value();
      if (!ubd::cli::parse_double_list(text, &v) || v.size() != 2 || !(v[0] > v[1]) || !(v[1] > 0)) {
        std::fprintf(stderr, "ubd-offline bundle: --fppi needs HI,LO with HI > LO > 0, got '%s'\n", text);
        return 2;
      }
      fppi_hi = v[0], fppi_lo = v[1];
    } else if (a == "--max-images") {
      const char* text = args.value();
      if (!ubd::cli::parse_int(text, &max_images, 1)) {
        std::fprintf(stderr, "ubd-offline bundle: --max-images needs a positive integer, got '%s'\n", text);
        return 2;
      }
    } else if (a == "--agree") {
      std::vector<float> v;
      const char* text = args.value();
      if (!parse_floats(text, &v) || v.size() != 2 || !(v[0] > 0 && v[0] <= 1) || !(v[1] >= 0 && v[1] <= 100)) {
        std::fprintf(stderr,
                     "ubd-offline bundle: --agree needs IOU,WEIGHT with 0 < IOU <= 1, 0 <= WEIGHT <= 100, got '%s'\n",
                     text);
        return 2;
      }
      agree_iou = v[0], agree_weight = v[1];
    } else if (a == "--box-vote") {
      box_vote = true;
    } else if (a == "--member-vote") {
      std::vector<float> v;
      const char* text = args.value();
      if (!parse_floats(text, &v) || v.size() != 1 || !(v[0] > 0 && v[0] <= 1)) {
        std::fprintf(stderr, "ubd-offline bundle: --member-vote needs an IoU with 0 < IOU <= 1, got '%s'\n", text);
        return 2;
      }
      member_vote_iou = v[0];
    } else if (a == "--out") {
      out = args.value();
    } else {
      std::fprintf(stderr, "ubd-offline bundle: unknown argument %s\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (members.empty() || out.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if ((box_vote || member_vote_iou > 0) && !(agree_iou > 0)) {
    std::fprintf(stderr, "ubd-offline bundle: %s needs --agree IOU,WEIGHT\n",
                 box_vote ? "--box-vote" : "--member-vote");
    return 2;
  }
  if (!street_dir.empty() && neg_dir.empty()) {
    std::fprintf(stderr, "ubd-offline bundle: --calibrate-street adds frames to --calibrate-neg's images: give both\n");
    return 2;
  }
  if (!neg_dir.empty())
    for (std::size_t m = 1; m < members.size(); ++m)
      if (members[m].explicit_calibration) {
        std::fprintf(stderr,
                     "ubd-offline bundle: member %zu (%s) gives scale,offset and --calibrate-neg would choose them: "
                     "give one or the other\n",
                     m, members[m].path.c_str());
        return 2;
      }

  ubd::BundleSpec spec;
  for (const MemberArg& m : members) spec.members.push_back(m.spec);
  if (agree_iou > 0) {
    spec.fusion = ubd::bundle_blob::Fusion::kAgreement;
    spec.agree_iou = agree_iou, spec.agree_weight = agree_weight;
    spec.agree_box_vote = box_vote;
    spec.member_vote_iou = member_vote_iou;
  }
  // The bundle's NMS is its first member's: members trained with the toolbox defaults agree.
  {
    ubd::eval::DetectorRunner first;
    if (!first.open_bytes(members[0].spec.blob, &error)) {
      std::fprintf(stderr, "ubd-offline bundle: member 0 (%s): %s\n", members[0].path.c_str(), error.c_str());
      return 1;
    }
    ubd::copy_nms(first.model().params(), &spec);
  }
  if (!neg_dir.empty()) {
    if (!calibrate(&members, neg_dir, street_dir, max_images, fppi_hi, fppi_lo, spec, &error)) {
      std::fprintf(stderr, "ubd-offline bundle: calibration: %s\n", error.c_str());
      return 1;
    }
    for (std::size_t m = 0; m < members.size(); ++m) spec.members[m] = members[m].spec;
  }
  const std::vector<std::uint8_t> bytes = ubd::build_bundle_blob(spec, &error);
  if (bytes.empty()) {
    // The engine's message numbers the members: say which files those are.
    std::string which;
    for (std::size_t m = 0; m < members.size(); ++m)
      which += (m ? ", " : "") + std::to_string(m) + " = " + members[m].path;
    std::fprintf(stderr, "ubd-offline bundle: %s (members: %s)\n", error.c_str(), which.c_str());
    return 1;
  }
  if (!ubd::cli::write_file_atomically(out, std::string(bytes.begin(), bytes.end()), &error)) {
    std::fprintf(stderr, "ubd-offline bundle: %s\n", error.c_str());
    return 1;
  }
  ubd::eval::DetectorRunner check;
  check.open_bytes(bytes, &error);
  const ubd::PyramidConfig pc = check.model().pyramid_config();
  std::printf("%s: %zu bytes, %d members, one pyramid padded %dx%d px down to %dx%d px levels\n", out.c_str(),
              bytes.size(), check.model().member_count(), pc.pad_h, pc.pad_w, pc.min_h, pc.min_w);
  if (check.model().fusion() == ubd::bundle_blob::Fusion::kAgreement) {
    const ubd::AgreementParams& agree = check.model().agreement();
    std::printf("  fusion: agreement (IoU >= %g adds %g x the later member's score%s", static_cast<double>(agree.iou),
                static_cast<double>(agree.weight), agree.box_vote ? ", box voting" : "");
    if (agree.member_vote_iou > 0)
      std::printf(", box voting inside members at IoU >= %g", static_cast<double>(agree.member_vote_iou));
    std::printf(")\n");
  } else {
    std::printf("  fusion: union (one NMS over every member's windows)\n");
  }
  for (int m = 0; m < check.model().member_count(); ++m) {
    const ubd::detector_blob::DetectorParams& p = check.model().member(m).params();
    const ubd::MemberMapping& map = check.model().mapping(m);
    std::printf(
        "  member %d %s: %dx%d in %dx%d, pad %dx%d, %d trees; box: side %.4gh, top y%+.4gh, cx%+.4gw; "
        "score*%.6g%+.6g%s%s\n",
        m, members[static_cast<std::size_t>(m)].path.c_str(), p.model_h, p.model_w, p.padded_h, p.padded_w, p.pad_h,
        p.pad_w, p.tree_count, static_cast<double>(map.side_per_h), static_cast<double>(map.top_per_h),
        static_cast<double>(map.dx_per_w), static_cast<double>(map.score_scale), static_cast<double>(map.score_offset),
        map.label[0] ? "; label " : "", map.label);
  }
  return 0;
}

}  // namespace

UBD_COMMAND(bundle, "combine 1-4 detector blobs into one bundle over one pyramid (optionally calibrated)", run_bundle);
