// `ubd-offline plot-curve`: a PNG line chart from a CSV of points, for results that no single
// tool run produces (a learning curve over separate trainings, each scored by eval-detect).
// CSV: a header line, then `series,x,y` per point; points of a series are drawn in x order.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/cli/command.h"
#include "engine/cli/option_reader.h"
#include "engine/cli/number_text.h"
#include "models/common/plot.h"

namespace ubd {
namespace {

constexpr const char* kUsage =
    "usage: ubd-offline plot-curve --csv FILE --out PNG [options]\n"
    "  --csv FILE        header line, then series,x,y per point (numbers finite)\n"
    "  --out PNG         the chart (written complete or not at all)\n"
    "  --title T  --x-label T  --y-label T\n"
    "  --log-x           logarithmic x axis (x > 0)\n"
    "  --y-range LO,HI   y axis range (default: the data's, padded)\n";

constexpr std::size_t kMaxPointTicks = 12;

// Reads the points; false with a message naming the file and line.
bool read_points(const std::string& path, std::vector<plot::Series>* out, std::string* error) {
  std::ifstream in(path);
  if (!in) return *error = "cannot read '" + path + "'", false;
  std::map<std::string, plot::Series> by_label;
  std::vector<std::string> order;
  std::string line;
  int n = 0;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1 || line.empty()) continue;  // the header
    std::stringstream ss(line);
    std::string label, xs, ys, extra;
    double x = 0, y = 0;
    if (!std::getline(ss, label, ',') || !std::getline(ss, xs, ',') || !std::getline(ss, ys, ',') ||
        std::getline(ss, extra, ',') || label.empty() || !cli::parse_double(xs, &x) || !cli::parse_double(ys, &y))
      return *error = path + ":" + std::to_string(line_no) + ": expected series,x,y with finite numbers", false;
    if (!by_label.count(label)) order.push_back(label), by_label[label].label = label;
    by_label[label].x.push_back(x), by_label[label].y.push_back(y);
    ++n;
  }
  if (n == 0) return *error = "'" + path + "' has no points", false;
  for (const std::string& label : order) {
    plot::Series s = by_label[label];
    std::vector<std::size_t> idx(s.x.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
    plot::Series sorted{s.label, {}, {}};
    for (std::size_t i : idx) sorted.x.push_back(s.x[i]), sorted.y.push_back(s.y[i]);
    out->push_back(sorted);
  }
  return true;
}

// Axis range over all series with a margin: 5% of the span on a linear axis (or of the value
// when all are equal), a factor 1.2 either side on a logarithmic one.
void fit_range(const std::vector<plot::Series>& series, bool use_x, bool log, double* lo, double* hi) {
  *lo = INFINITY, *hi = -INFINITY;
  for (const auto& s : series)
    for (double v : use_x ? s.x : s.y) *lo = std::min(*lo, v), *hi = std::max(*hi, v);
  if (log) {
    *lo /= 1.2, *hi *= 1.2;
    return;
  }
  const double pad = *hi > *lo ? 0.05 * (*hi - *lo) : std::max(1.0, std::abs(*hi) * 0.1);
  *lo -= pad, *hi += pad;
}

int run_plot_curve(int argc, char** argv) {
  std::string csv, out;
  plot::LineChart chart;
  bool y_range = false;
  cli::OptionReader args("plot-curve", argc, argv);
  while (args.next()) {
    const std::string& a = args.option();
    if (a == "--csv") csv = args.value();
    else if (a == "--out") out = args.value();
    else if (a == "--title") chart.title = args.value();
    else if (a == "--x-label") chart.x_label = args.value();
    else if (a == "--y-label") chart.y_label = args.value();
    else if (a == "--log-x") chart.log_x = true;
    else if (a == "--y-range") {
      const std::string v = args.value();
      const std::size_t comma = v.find(',');
      if (comma == std::string::npos || !cli::parse_double(v.substr(0, comma), &chart.y_min) ||
          !cli::parse_double(v.substr(comma + 1), &chart.y_max) || !(chart.y_min < chart.y_max)) {
        std::fprintf(stderr, "plot-curve: --y-range expects LO,HI with LO < HI, got '%s'\n", v.c_str());
        return 2;
      }
      y_range = true;
    } else if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      std::fprintf(stderr, "plot-curve: unknown option '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (csv.empty() || out.empty()) {
    std::fprintf(stderr, "plot-curve: --csv and --out are required\n%s", kUsage);
    return 2;
  }
  std::string error;
  if (!read_points(csv, &chart.series, &error)) {
    std::fprintf(stderr, "plot-curve: %s\n", error.c_str());
    return 1;
  }
  if (chart.log_x)
    for (const auto& s : chart.series)
      for (double x : s.x)
        if (!(x > 0)) {
          std::fprintf(stderr, "plot-curve: %s: x must be > 0 on a logarithmic axis\n", csv.c_str());
          return 1;
        }
  fit_range(chart.series, true, chart.log_x, &chart.x_min, &chart.x_max);
  // A learning curve has few x values (often no power of ten among them): tick each one.
  std::vector<double> xs;
  for (const auto& s : chart.series) xs.insert(xs.end(), s.x.begin(), s.x.end());
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  if (xs.size() <= kMaxPointTicks) chart.x_ticks = xs;
  if (!y_range) fit_range(chart.series, false, false, &chart.y_min, &chart.y_max);
  if (!plot::write_line_chart(chart, out, &error)) {
    std::fprintf(stderr, "plot-curve: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace ubd

// Registered by hand: the command name has a hyphen (UBD_COMMAND stringifies an identifier).
static const int kPlotCurveRegistered = ubd::cli::register_command(
    "plot-curve", "PNG line chart from a CSV of series,x,y points (learning curves)", ubd::run_plot_curve);
