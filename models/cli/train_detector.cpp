// `ubd-offline train-detector`: trains an upper-body, half-body or full-body detector blob
// (models/trainer) and writes a short training report beside it (BLOB.train.txt) for the model
// card; for the non-square shapes the report ends with the mapping of its boxes to the upper-body square.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/cli/command.h"
#include "engine/cli/option_reader.h"
#include "engine/cli/output_file.h"
#include "engine/core/upper_body.h"
#include "models/cli/positive_options.h"
#include "models/format/detector_blob.h"
#include "models/eval/annotation.h"
#include "models/format/blob_writer.h"
#include "engine/cli/number_text.h"
#include "models/trainer/parallel.h"
#include "models/trainer/trainer.h"
#include "models/trainer/training_windows.h"

namespace {
using namespace ubd::train;
using ubd::cli::parse_double;
using ubd::cli::parse_double_list;
using ubd::cli::parse_int;
using ubd::cli::parse_int_list;

constexpr const char* kUsage =
    "usage: ubd-offline train-detector --pos DIR|--pos-boxes CSV --neg DIR --out BLOB [options]\n"
    "  --pos DIR            INRIA-convention pedestrian crops (shared/data/inria_pos)\n"
    "  --extra-pos DIR      more crops of the same convention (e.g. shared/data/mit_pos)\n"
    "  --pos-boxes CSV      crops with a person box, lines file,x,y,w,h (head top to feet, 0-based\n"
    "                       continuous pixels; models/trainer/POSITIVE_BOXES.md); repeatable, with or\n"
    "                       without --pos; the window runs past a tight crop padded as at a frame border\n"
    "  --pos-root DIR       folder that relative file names in the CSVs start from (default: as given)\n"
    "  --max-pos-boxes N    use only the first N box lines over all CSVs (learning curves)\n"
    "  --neg DIR            person-free images (shared/data/negatives)\n"
    "  --variant a|b|c|d    channel set: a GM+HOG, b LUV+GM+HOG, c LUV+GM+HOG+LBP, d GM+HOG+LBP (default b)\n"
    "  --rounds LIST        trees per bootstrapping round (default 32,128,512,2048)\n"
    "  --boost discrete|real  leaf rule (default discrete, the toolbox's)\n"
    "  --tree-depth D       levels of every tree, 1-4 (default 2, the paper's; depths 2-4 run the engine's\n"
    "                       SIMD kernels, depth 1 its scalar general walk)\n"
    "  --initial-neg N      random negative windows (default 10000)\n"
    "  --neg-per-image N    false positives mined per image and round (default 25)\n"
    "  --max-neg N          accumulated negatives kept (default 25000)\n"
    "  --no-part-neg        no torso/legs negatives from the positive crops\n"
    "  --part-boxes CSV     crops with a person box (as --pos-boxes, same --pos-root) that give only\n"
    "                       person-part negatives and part mining, never positives; repeatable\n"
    "  --rotations LIST     positive augmentation angles in degrees (default -3,0,3)\n"
    "  --no-nested-parts    no nested/shifted person-part squares (training_windows.h)\n"
    "  --mining-margin X    mine windows scoring up to X below every stage threshold (default 0)\n"
    "  --neg-upscales LIST  scales at which the person-free images are mined (1 to 4; default 1)\n"
    "  --neg-mirror         also mine the person-free images' mirror images\n"
    "  --parts-per-crop N   person-part mistakes mined per positive crop and round (default 3, 0 = off)\n"
    "  --shape upperbody|halfbody|fullbody  model window (default upperbody: 40 px square in 64;\n"
    "                       halfbody: head top to waist, 48x40 (h x w) in 72x64, mapped to the upper-body\n"
    "                       square by side 0.82 h, top y, same centre; fullbody: 100x41 (h x w) in 128x64,\n"
    "                       the INRIA window, mapped by side 0.3936 h, top y + 0.02 h, same centre)\n"
    "  --object PX --padded PX  square window geometry (upper body; default 40 in 64)\n"
    "  --street-neg DIR     street frames with person masks (DIR/frames, DIR/person_masks; shared/data/camvid):\n"
    "                       random windows and mined false positives clear of the dilated mask\n"
    "  --street-margin PX   mask dilation (default 8)   --street-initial-neg N  (default 5000)\n"
    "  --max-street-images N  use only the first N frames\n"
    "  --edge-cut F         add an edge-cut copy (bottom or side padded as at a frame border) of this\n"
    "                       fraction of the positive windows (default 0)\n"
    "  --edge-cut-cells B,S  most cells cut at the bottom / a side (default 0,0 = the frame padding, 3)\n"
    "  --near-miss          add near-miss squares (IoU 0.43-0.46) to the person-part negatives\n"
    "  --lower-parts        add six smaller squares lower on the body (chest and belly, IoU 0.19-0.42)\n"
    "                       to the person-part negatives (upper and half body)\n"
    "  --edge-cut-parts F   add an edge-cut copy (cut as the positives' copies, --edge-cut-cells) of this\n"
    "                       fraction of the person-part negatives (default 0)\n"
    "  --frame-cut-mining   mine person parts also on a copy of each crop cut by the frame's bottom 0.5-0.65\n"
    "                       of the person's height below the head top (upper and half body)\n"
    "  --frame-cut-max-iou X  there, only windows of IoU < X with the person's box (0 < X <= 0.5, default 0.5)\n"
    "  --max-pos-images N --max-neg-images N  use only the first N files (tiny runs)\n"
    "  --min-pos N          refuse fewer positive windows (default 100)\n"
    "  --cascade toolbox|tight  stage thresholds: the toolbox's -1, relaxed to keep 99% of the\n"
    "                       positives (default), or raised to the kept positives' lowest running\n"
    "                       score (direct backward pruning; ubd-offline tighten-cascade does it to a blob)\n"
    "  --cascade-keep F     tight: fraction of the passing positives kept, highest scores (default 1)\n"
    "  --cascade-reject F   fraction of the training positives the cascade may reject, those whose\n"
    "                       running scores dip lowest (default 0.01; models/trainer/CASCADE_RULES.md)\n"
    "  --seed N --threads N (default 1, all cores)\n";

const char* shape_name(WindowShape s) {
  return s == WindowShape::kFullBody ? "fullbody" : s == WindowShape::kHalfBody ? "halfbody" : "upperbody";
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

std::string join_numbers(const std::vector<double>& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? "," : "") << v[i];
  return o.str();
}

std::string report_text(const TrainerConfig& c, const TrainReport& r, char variant) {
  std::ostringstream o;
  const WindowGeometry& g = c.geometry;
  o << "variant " << variant << "\nchannels " << c.channels.channel_count() << "\nfeatures " << r.features << "\nshape "
    << shape_name(c.shape) << "\nwindow object " << g.object_h << "x" << g.object_w << " padded " << g.padded_h << "x"
    << g.padded_w << " frame_pad " << g.frame_pad_h << "x" << g.frame_pad_w << "\nstreet_negatives_dir "
    << c.street_negatives_dir << "\nstreet_mask_margin " << c.street_mask_margin << "\nstreet_images "
    << r.street_images << "\nstreet_random_negatives " << r.street_negatives << "\nedge_cut_fraction "
    << c.edge_cut_fraction << "\nedge_cut_cells " << c.edge_cut_max_bottom << "," << c.edge_cut_max_side
    << "\nedge_cut_positives " << r.edge_cut_positives << "\nedge_cut_part_fraction " << c.edge_cut_part_fraction
    << "\nedge_cut_parts " << r.edge_cut_parts << "\nnear_miss " << c.near_miss_negatives << "\nlower_parts "
    << c.lower_part_negatives << "\npart_negatives_on " << c.person_part_negatives << "\nparts_per_crop "
    << c.parts_per_crop << "\nframe_cut_mining " << c.frame_cut_part_mining << "\nframe_cut_max_iou "
    << c.frame_cut_part_max_iou << "\nboost " << (c.boost == BoostKind::kDiscrete ? "discrete" : "real")
    << "\ntree_depth " << c.tree_depth << "\nnested_parts " << c.nested_part_negatives << "\nmining_margin "
    << c.mining_margin << "\nnegative_upscales " << join_numbers(c.negative_upscales) << "\nmirror_negative_images "
    << c.mirror_negative_images << "\nrotations " << c.rotations_deg.size() << "\nextra_positives "
    << c.extra_positives_dir << "\npositive_box_csvs " << join(c.positive_box_csvs) << "\nmax_positive_boxes "
    << c.max_positive_boxes << "\npositive_boxes " << r.positive_boxes << "\npart_box_csvs " << join(c.part_box_csvs)
    << "\npart_box_images " << r.part_box_images << "\nseed " << c.seed << "\nthreads " << c.threads
    << "\npositive_images " << r.positive_images << "\npositives " << r.positives << "\npart_negatives "
    << r.part_negatives << "\nrandom_negatives " << r.random_negatives << "\nnegative_images " << r.negative_images
    << "\nlowest_stage_threshold " << r.lowest_stage_threshold << "\nrelaxed_stages " << r.relaxed_stages
    << "\npositive_rejection " << r.positive_rejection << "\ntraining_positive_recall " << r.training_positive_recall
    << "\nsample_seconds " << r.sample_seconds << "\n";
  if (c.cascade_rule == CascadeRule::kTight) o << "cascade tight\ncascade_keep " << c.cascade_keep << "\n";
  if (c.max_positive_rejection != TrainerConfig{}.max_positive_rejection)
    o << "cascade_reject " << c.max_positive_rejection << "\n";
  for (std::size_t i = 0; i < r.rounds.size(); ++i) {
    const RoundReport& rr = r.rounds[i];
    o << "round " << i + 1 << " trees " << rr.trees << " negatives " << rr.negatives << " boost_s " << rr.boost_seconds
      << " first_err " << rr.first_error << " last_err " << rr.last_error << " mined " << rr.mined << " street "
      << rr.mined_street << " parts " << rr.mined_parts << " cut_parts " << rr.mined_cut_parts << " mine_s "
      << rr.mine_seconds << "\n";
  }
  o << "total_seconds " << r.total_seconds << "\n";
  if (c.shape == WindowShape::kFullBody) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "upper_body_mapping detection box (x, y, w, h) -> upper-body square: side %.4f h, top y + %.4f h, "
                  "centre x + w/2 (person height %.2f h from y + %.2f h)\n",
                  ubd::kUpperBodySidePerHeight * kFullBodyPersonPerObject, kFullBodyHeadTopInObject,
                  kFullBodyPersonPerObject, kFullBodyHeadTopInObject);
    o << buf;
  }
  if (c.shape == WindowShape::kHalfBody) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "upper_body_mapping detection box (x, y, w, h) -> upper-body square: side %.4f h, top y + 0 h, "
                  "centre x + w/2 (head top to waist)\n",
                  ubd::kUpperBodySidePerHeight / kHalfBodyObjectPerPerson);
    o << buf;
  }
  return o.str();
}

int run_train_detector(int argc, char** argv) {
  TrainerConfig cfg;
  cfg.threads = default_thread_count();
  char variant = 'b';
  std::string out_path;
  int object_px = 0, padded_px = 0;
  ubd::cli::OptionReader args("train-detector", argc, argv);
  while (args.next()) {
    const std::string& a = args.option();
    auto int_value = [&](int* dst) {
      const char* v = args.value();
      if (!parse_int(v, dst)) args.refuse(a + " expects an integer, got '" + v + "'");
    };
    if (ubd::cli::read_positive_option(args, &cfg)) continue;
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    } else if (a == "--neg") cfg.negatives_dir = args.value();
    else if (a == "--out") out_path = args.value();
    else if (a == "--variant") {
      const char* v = args.value();
      variant = v[0];
      if (std::strlen(v) != 1 || !variant_channels(variant, &cfg.channels))
        args.refuse(std::string("unknown variant '") + v + "' (a, b, c or d)");
    } else if (a == "--rounds") {
      if (!parse_int_list(args.value(), &cfg.rounds)) args.refuse("--rounds expects a comma list of tree counts");
    } else if (a == "--neg-upscales") {
      const char* v = args.value();
      if (!parse_double_list(v, &cfg.negative_upscales, 1.0, 4.0))
        args.refuse(std::string("--neg-upscales expects a comma list of factors within [1, 4], got '") + v + "'");
    } else if (a == "--neg-mirror") {
      cfg.mirror_negative_images = true;
    } else if (a == "--boost") {
      const std::string v = args.value();
      if (v == "discrete") cfg.boost = BoostKind::kDiscrete;
      else if (v == "real") cfg.boost = BoostKind::kReal;
      else args.refuse("--boost is discrete or real");
    } else if (a == "--initial-neg") int_value(&cfg.initial_negatives);
    else if (a == "--neg-per-image") int_value(&cfg.negatives_per_image);
    else if (a == "--max-neg") int_value(&cfg.max_negatives);
    else if (a == "--tree-depth") {
      const char* v = args.value();
      if (!parse_int(v, &cfg.tree_depth, 1, ubd::train::kMaxTreeDepth))
        args.refuse("--tree-depth expects 1.." + std::to_string(ubd::train::kMaxTreeDepth) + ", got '" + v + "'");
    } else if (a == "--parts-per-crop") int_value(&cfg.parts_per_crop);
    else if (a == "--no-part-neg") cfg.person_part_negatives = false;
    else if (a == "--part-boxes") cfg.part_box_csvs.push_back(args.value());
    else if (a == "--no-nested-parts") cfg.nested_part_negatives = false;
    else if (a == "--frame-cut-mining") cfg.frame_cut_part_mining = true;
    else if (a == "--frame-cut-max-iou") {
      const char* v = args.value();
      if (!parse_double(v, &cfg.frame_cut_part_max_iou, 1e-9, 0.5))
        args.refuse(std::string("--frame-cut-max-iou expects an IoU in (0, 0.5], got '") + v + "'");
    } else if (a == "--edge-cut-parts") {
      const char* v = args.value();
      if (!parse_double(v, &cfg.edge_cut_part_fraction, 0.0, 1.0))
        args.refuse(std::string("--edge-cut-parts expects a fraction in [0, 1], got '") + v + "'");
    } else if (a == "--mining-margin") {
      const char* v = args.value();
      double margin = 0;
      if (!parse_double(v, &margin, 0.0, 1e6))
        args.refuse(std::string("--mining-margin expects a number >= 0, got '") + v + "'");
      cfg.mining_margin = static_cast<float>(margin);
    } else if (a == "--object") int_value(&object_px);
    else if (a == "--padded") int_value(&padded_px);
    else if (a == "--shape") {
      const std::string v = args.value();
      if (v == "upperbody") cfg.shape = WindowShape::kUpperBody;
      else if (v == "fullbody") cfg.shape = WindowShape::kFullBody;
      else if (v == "halfbody") cfg.shape = WindowShape::kHalfBody;
      else args.refuse("--shape is upperbody, halfbody or fullbody");
    } else if (a == "--street-neg") cfg.street_negatives_dir = args.value();
    else if (a == "--street-margin") int_value(&cfg.street_mask_margin);
    else if (a == "--street-initial-neg") int_value(&cfg.street_initial_negatives);
    else if (a == "--max-street-images") int_value(&cfg.max_street_images);
    else if (a == "--near-miss") cfg.near_miss_negatives = true;
    else if (a == "--lower-parts") cfg.lower_part_negatives = true;
    else if (a == "--cascade") {
      const std::string v = args.value();
      if (v == "toolbox") cfg.cascade_rule = CascadeRule::kToolbox;
      else if (v == "tight") cfg.cascade_rule = CascadeRule::kTight;
      else args.refuse("--cascade is toolbox or tight");
    } else if (a == "--cascade-keep") {
      const char* v = args.value();
      if (!parse_double(v, &cfg.cascade_keep, 0.0, 1.0) || !(cfg.cascade_keep > 0.0))
        args.refuse(std::string("--cascade-keep expects a fraction in (0, 1], got '") + v + "'");
    } else if (a == "--cascade-reject") {
      const char* v = args.value();
      if (!parse_double(v, &cfg.max_positive_rejection, 0.0, 1.0) || !(cfg.max_positive_rejection < 1.0))
        args.refuse(std::string("--cascade-reject expects a fraction in [0, 1), got '") + v + "'");
    } else if (a == "--max-neg-images") int_value(&cfg.max_negative_images);
    else {
      std::fprintf(stderr, "train-detector: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (variant == 'b') variant_channels('b', &cfg.channels);
  cfg.geometry = window_geometry(cfg.shape);
  if (object_px || padded_px) {
    if (cfg.shape != WindowShape::kUpperBody) {
      std::fprintf(stderr, "train-detector: --object/--padded set the square upper-body window only\n");
      return 2;
    }
    if (object_px) cfg.geometry.object_h = cfg.geometry.object_w = object_px;
    if (padded_px) cfg.geometry.padded_h = cfg.geometry.padded_w = padded_px;
    // The pyramid pads frames by the square window's context.
    cfg.geometry.frame_pad_h = cfg.geometry.frame_pad_w = (cfg.geometry.padded_h - cfg.geometry.object_h) / 2;
  }
  if (cfg.max_positive_boxes < 0) {
    std::fprintf(stderr, "train-detector: --max-pos-boxes must be >= 0\n");
    return 2;
  }
  if ((cfg.positives_dir.empty() && cfg.positive_box_csvs.empty()) || cfg.negatives_dir.empty() || out_path.empty()) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  ubd::DetectorModelData model;
  TrainReport report;
  std::string error;
  if (!train_detector(cfg, &model, &report, &error)) {
    std::fprintf(stderr, "train-detector: %s\n", error.c_str());
    return 1;
  }
  // Complete or absent: an earlier blob stays until the new one is whole.
  std::size_t blob_bytes = 0;
  if (!ubd::write_detector_blob(model, out_path, "cannot build blob: ", &blob_bytes, &error)) {
    std::fprintf(stderr, "train-detector: %s\n", error.c_str());
    return 1;
  }
  const std::string text = report_text(cfg, report, variant);
  if (!ubd::cli::write_file_atomically(out_path + ".train.txt", text, &error))
    std::fprintf(stderr, "train-detector: %s\n", error.c_str());
  std::fprintf(stderr, "%s", text.c_str());
  std::printf("wrote %s (%zu bytes, %zu trees) in %.0f s\n", out_path.c_str(), blob_bytes,
              model.stage_thresholds.size(), report.total_seconds);
  return 0;
}

}  // namespace

// Registered by hand: UBD_COMMAND stringifies an identifier and the name has a hyphen.
static const int kTrainDetectorRegistered = ubd::cli::register_command(
    "train-detector", "train an upper-body or full-body detector blob (AdaBoost soft cascade, bootstrapping)",
    run_train_detector);
