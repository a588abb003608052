// PNG plots for the evaluation tools: line charts (linear or log axes, legend) and
// labelled heat maps (confusion matrices). Drawn with OpenCV primitives, written with imwrite.
#pragma once

#include <string>
#include <vector>

namespace ubd::plot {

struct Series {
  std::string label;
  std::vector<double> x, y;
};

struct LineChart {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  // axis ranges (positive when logarithmic)
  std::vector<double> x_ticks, y_ticks;               // empty: chosen automatically
  std::vector<Series> series;
  int width = 800, height = 600;
};

struct HeatMap {
  std::string title, x_label, y_label;
  std::vector<std::string> row_labels, col_labels;
  std::vector<double> values;  // row-major, rows x cols
  bool normalise_rows = true;  // colour by the row's fraction (confusion matrices); cells print the raw value
  int cell = 64;
};

// Write the chart; false (and *error) when the PNG cannot be written or the input is inconsistent.
bool write_line_chart(const LineChart& chart, const std::string& png_path, std::string* error);
bool write_heat_map(const HeatMap& map, const std::string& png_path, std::string* error);

}  // namespace ubd::plot
