#include "models/cli/positive_options.h"

#include <cstdint>
#include <string>
#include <vector>

#include "engine/cli/number_text.h"

namespace ubd::cli {
namespace {

int whole(OptionReader& args) {
  const std::string option = args.option();
  const char* v = args.value();
  int n = 0;
  if (!parse_int(v, &n)) args.refuse(option + " expects an integer, got '" + v + "'");
  return n;
}

}  // namespace

bool read_positive_option(OptionReader& args, train::TrainerConfig* cfg) {
  const std::string& a = args.option();
  if (a == "--pos") cfg->positives_dir = args.value();
  else if (a == "--extra-pos") cfg->extra_positives_dir = args.value();
  else if (a == "--pos-boxes") cfg->positive_box_csvs.push_back(args.value());
  else if (a == "--pos-root") cfg->positive_box_root = args.value();
  else if (a == "--max-pos-boxes") cfg->max_positive_boxes = whole(args);
  else if (a == "--max-pos-images") cfg->max_positive_images = whole(args);
  else if (a == "--min-pos") cfg->min_positives = whole(args);
  else if (a == "--threads") cfg->threads = whole(args);
  else if (a == "--seed") cfg->seed = static_cast<std::uint64_t>(whole(args));
  else if (a == "--rotations") {
    if (!parse_double_list(args.value(), &cfg->rotations_deg, -45, 45))
      args.refuse("--rotations expects a comma list of angles within +-45 degrees");
  } else if (a == "--edge-cut") {
    const char* v = args.value();
    if (!parse_double(v, &cfg->edge_cut_fraction, 0, 1))
      args.refuse(std::string("--edge-cut expects a fraction in [0, 1], got '") + v + "'");
  } else if (a == "--edge-cut-cells") {
    std::vector<int> v;
    if (!parse_int_list(args.value(), &v, 0) || v.size() != 2)
      args.refuse("--edge-cut-cells expects BOTTOM,SIDE cell counts >= 0");
    cfg->edge_cut_max_bottom = v[0], cfg->edge_cut_max_side = v[1];
  } else {
    return false;
  }
  return true;
}

}  // namespace ubd::cli
