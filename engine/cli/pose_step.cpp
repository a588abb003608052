#include "engine/cli/pose_step.h"

#include <algorithm>
#include <cmath>
#include <vector>

#if UBD_CLI_OPENCV
#include <opencv2/imgproc.hpp>
#endif

#include "engine/cli/pose_engine.h"
#include "engine/core/upper_body.h"

namespace ubd::cli {
namespace {

constexpr int kNoPose = -1;  // the classifier refused this detection's square

class PoseAnnotator : public DetectionAnnotator {
 public:
  bool load(const std::string& path, std::string* error) { return engine_.load(path, error); }

  bool annotate(const ImageView& frame, const FrameImage&, std::vector<AnnotatedDetection>* dets,
                std::string*) override {
    labels_.assign(dets->size(), kNoPose);
    for (std::size_t i = 0; i < dets->size(); ++i) {
      AnnotatedDetection& d = (*dets)[i];
      PoseResult r;
      if (engine_.classifier.classify(frame, pose_square(d.detection.box), &r) != Status::kOk) continue;
      if (!d.json_fields.empty()) d.json_fields += ", ";
      d.json_fields += std::string("\"pose\": {\"label\": \"") + pose_class_name(r.label) +
                       "\", \"scores\": " + pose_scores_json(r) + "}";
      d.label += d.label.empty() ? pose_class_name(r.label) : std::string(" ") + pose_class_name(r.label);
      labels_[i] = static_cast<int>(r.label);
    }
    return true;
  }

  void draw(FrameImage& canvas, std::size_t index, const AnnotatedDetection& det) const override {
#if UBD_CLI_OPENCV
    if (index >= labels_.size() || labels_[index] == kNoPose) return;
    // Compass angle of class k: N = up, clockwise in 45-degree steps.
    const double angle = labels_[index] * 3.14159265358979 / 4;
    const Box ub = pose_square(det.detection.box);
    const cv::Point2d c(ub.x + ub.w / 2, ub.y + ub.h / 2);
    const double len = 0.45 * ub.w;
    const cv::Point2d tip(c.x + len * std::sin(angle), c.y - len * std::cos(angle));
    cv::arrowedLine(canvas, c, tip, cv::Scalar(0, 200, 255), std::max(2, static_cast<int>(ub.w / 25)), cv::LINE_AA, 0,
                    0.3);
#else
    (void)canvas;
    (void)index;
    (void)det;
#endif
  }

 private:
  PoseEngine engine_;
  std::vector<int> labels_;  // per detection of the last annotate(): its class, or kNoPose
};

}  // namespace

std::unique_ptr<DetectionAnnotator> make_pose_annotator(const std::string& path, std::string* error) {
  auto a = std::make_unique<PoseAnnotator>();
  if (!a->load(path.empty() ? default_pose_model() : path, error)) return nullptr;
  return a;
}

}  // namespace ubd::cli
