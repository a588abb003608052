#include "models/trainer/window_jobs.h"

#include <algorithm>
#include <mutex>

#include "engine/cli/progress.h"
#include "models/trainer/image_folder.h"
#include "models/trainer/parallel.h"
#include "models/trainer/window_crop.h"
#include "models/trainer/window_features.h"

namespace ubd::train {

namespace {

// See window_jobs.h: non-colour channels are 0 where the window lies outside the image.
void zero_padding_cells(const WindowJob& job, int width, int height, const FeatureSetup& setup, float* features) {
  const WindowGeometry& g = setup.geometry;
  const int cells_h = g.cells_h(), cells_w = g.cells_w();
  const double s = static_cast<double>(job.object.w) / g.object_w;  // image pixels per window pixel
  const double x0 = job.object.x + 0.5 * job.object.w - 0.5 * g.padded_w * s;
  const double y0 = job.object.y + 0.5 * job.object.h - 0.5 * g.padded_h * s;
  const double cell = g.shrink * s;
  std::vector<bool> outside(static_cast<std::size_t>(cells_h * cells_w), false);
  bool any = false;
  for (int r = 0; r < cells_h; ++r)
    for (int c = 0; c < cells_w; ++c) {
      double cx = x0 + (c + 0.5) * cell, cy = y0 + (r + 0.5) * cell;
      if (job.mirror) cx = x0 + (cells_w - c - 0.5) * cell;  // the crop was flipped after cutting
      const bool out = cx < 0 || cy < 0 || cx >= width || cy >= height;
      outside[static_cast<std::size_t>(r * cells_w + c)] = out;
      any = any || out;
    }
  if (!any) return;
  for (int k = 0; k < setup.channels.channel_count(); ++k) {
    if (channel_kind(setup.channels, k) == ChannelKind::kColor) continue;
    float* plane = features + static_cast<std::size_t>(k) * cells_h * cells_w;
    for (int i = 0; i < cells_h * cells_w; ++i)
      if (outside[static_cast<std::size_t>(i)]) plane[i] = 0.f;
  }
}

}  // namespace

int window_feature_count(const FeatureSetup& s) {
  return s.channels.channel_count() * s.geometry.cells_h() * s.geometry.cells_w();
}

bool compute_window_features(const std::vector<std::string>& images, const std::vector<WindowJob>& jobs,
                             const FeatureSetup& setup, int threads, const std::string& label,
                             std::vector<float>* features, std::string* error) {
  const std::size_t nf = static_cast<std::size_t>(window_feature_count(setup));
  const std::size_t first_row = features->size() / nf;
  features->resize(features->size() + jobs.size() * nf);
  // Group jobs by image (stable: job order inside an image is kept).
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return jobs[a].image < jobs[b].image; });
  std::vector<std::size_t> group_start;
  for (std::size_t k = 0; k < order.size(); ++k)
    if (k == 0 || jobs[order[k]].image != jobs[order[k - 1]].image) group_start.push_back(k);
  group_start.push_back(order.size());
  const std::size_t groups = group_start.size() - 1;

  Progress progress(label, jobs.size());
  std::mutex error_mutex;
  bool failed = false;
  parallel_for(threads, groups, [&](std::size_t gb, std::size_t ge, int) {
    WindowFeatures wf;
    std::string err;
    if (!wf.init(setup.channels, setup.pyramid, setup.geometry, &err)) {
      std::lock_guard<std::mutex> lock(error_mutex);
      failed = true, *error = err;
      return;
    }
    for (std::size_t g = gb; g < ge; ++g) {
      cv::Mat image;
      const int image_index = jobs[order[group_start[g]]].image;
      if (!load_bgr(images[static_cast<std::size_t>(image_index)], &image, &err)) {
        std::lock_guard<std::mutex> lock(error_mutex);
        failed = true, *error = err;
        return;
      }
      // The image down to a job's frame_rows: a copy, since cut_window's border replication
      // would read the rows below the end of a view.
      cv::Mat cut_frame;
      for (std::size_t k = group_start[g]; k < group_start[g + 1]; ++k) {
        const WindowJob& job = jobs[order[k]];
        const int rows = job.frame_rows > 0 ? std::min(job.frame_rows, image.rows) : image.rows;
        if (rows < image.rows && cut_frame.rows != rows) cut_frame = image.rowRange(0, rows).clone();
        const cv::Mat& frame = rows < image.rows ? cut_frame : image;
        cv::Mat crop = cut_window(frame, job.object, setup.geometry, job.angle_deg, job.mirror);
        if (crop.empty()) {
          std::lock_guard<std::mutex> lock(error_mutex);
          failed = true,
          *error = "training window lies wholly outside image " + images[static_cast<std::size_t>(image_index)];
          return;
        }
        float* out = features->data() + (first_row + order[k]) * nf;
        if (!wf.compute_cut(crop, job.cut_bottom, job.cut_right, out, &err)) {
          std::lock_guard<std::mutex> lock(error_mutex);
          failed = true, *error = err;
          return;
        }
        zero_padding_cells(job, frame.cols, frame.rows, setup, out);
        progress.tick();
      }
      if (failed) return;
    }
  });
  progress.done();
  return !failed;
}

}  // namespace ubd::train
