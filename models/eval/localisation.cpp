#include "models/eval/localisation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "models/eval/robot_view.h"

namespace ubd::eval {
namespace {

std::string mean_sd(double mean, double sd) {
  char b[48];
  std::snprintf(b, sizeof b, "%+.3f ± %.3f", mean, sd);
  return b;
}

std::string stats_cells(const OffsetStats& s) {
  if (s.n == 0) return " 0 | - | - | - |";
  return " " + std::to_string(s.n) + " | " + mean_sd(s.mean.dx, s.sd.dx) + " | " + mean_sd(s.mean.dy, s.sd.dy) + " | " +
         mean_sd(s.mean.log_side, s.sd.log_side) + " |";
}

// Quotes a detector name for CSV when it holds a comma or a quote.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

Offsets offsets_of(const Box& d, const Box& g) {
  const double s = g.w;
  Offsets o;
  o.dx = ((d.x + 0.5 * d.w) - (g.x + 0.5 * g.w)) / s;
  o.dy = ((d.y + 0.5 * d.h) - (g.y + 0.5 * g.h)) / s;
  o.log_side = std::log(std::sqrt(static_cast<double>(d.w) * d.h) / s);
  return o;
}

OffsetStats localisation_stats(const std::vector<PersonMatch>& persons, float min_score) {
  OffsetStats st;
  Offsets sum, sq;
  for (const auto& p : persons) {
    if (!p.found || p.score < min_score) continue;
    const Offsets o = offsets_of(p.box, p.truth);
    ++st.n;
    sum.dx += o.dx, sum.dy += o.dy, sum.log_side += o.log_side;
    sq.dx += o.dx * o.dx, sq.dy += o.dy * o.dy, sq.log_side += o.log_side * o.log_side;
  }
  if (st.n == 0) return st;
  const double n = st.n;
  st.mean = Offsets{sum.dx / n, sum.dy / n, sum.log_side / n};
  if (st.n > 1) {
    auto sd = [n](double s, double q) { return std::sqrt(std::max(0.0, (q - s * s / n) / (n - 1))); };
    st.sd = Offsets{sd(sum.dx, sq.dx), sd(sum.dy, sq.dy), sd(sum.log_side, sq.log_side)};
  }
  return st;
}

std::string localisation_table_markdown(const std::vector<DetectorScore>& scores) {
  std::string t =
      "| detector | view | found (all) | dx/side | dy/side | ln(side ratio) | found at 1 FPPI | dx/side | dy/side | "
      "ln(side ratio) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : scores)
    t += "| " + s.name + " | " + view_name(s.view) + " |" + stats_cells(localisation_stats(s.persons)) +
         stats_cells(localisation_stats(s.persons, s.score_at_1_fppi)) + "\n";
  return t;
}

bool write_matches_csv(const std::string& path, const std::vector<DetectorScore>& scores,
                       const std::vector<AnnotatedImage>& set, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    *error = "cannot write " + path;
    return false;
  }
  std::fprintf(f,
               "detector,view,image,object,cut_row,gt_x,gt_y,gt_side,found,det_x,det_y,det_w,det_h,score,iou,"
               "at_1fppi,dx,dy,log_side\n");
  for (const auto& s : scores) {
    const std::string name = csv_field(s.name);
    for (const auto& p : s.persons) {
      const AnnotatedImage& img = set[static_cast<std::size_t>(p.image)];
      const std::string cut = s.view == View::kRobot ? std::to_string(robot_cut_row(img.persons)) : "";
      std::fprintf(f, "%s,%s,%s,%d,%s,%.2f,%.2f,%.2f,%d,", name.c_str(), view_name(s.view),
                   std::filesystem::path(img.image_path).filename().string().c_str(), p.person + 1, cut.c_str(),
                   p.truth.x, p.truth.y, p.truth.w, p.found ? 1 : 0);
      if (p.found) {
        const Offsets o = offsets_of(p.box, p.truth);
        std::fprintf(f, "%.2f,%.2f,%.2f,%.2f,%.6g,%.4f,%d,%.4f,%.4f,%.4f\n", p.box.x, p.box.y, p.box.w, p.box.h,
                     p.score, p.iou, p.score >= s.score_at_1_fppi ? 1 : 0, o.dx, o.dy, o.log_side);
      } else {
        std::fprintf(f, ",,,,,,0,,,\n");
      }
    }
  }
  const bool ok = std::fclose(f) == 0;
  if (!ok) *error = "cannot write " + path;
  return ok;
}

}  // namespace ubd::eval
