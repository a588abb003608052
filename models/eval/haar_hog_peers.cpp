// Haar and HOG peers (opencv_objdetect).
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "models/eval/peer_detectors.h"

namespace ubd::eval {
namespace {

// OpenCV's rectangles with their scores (0 where OpenCV gave none).
std::vector<Detection> detections(const std::vector<cv::Rect>& rects, const std::vector<double>& weights) {
  std::vector<Detection> out;
  for (std::size_t i = 0; i < rects.size(); ++i)
    out.push_back(Detection{Box{float(rects[i].x), float(rects[i].y), float(rects[i].width), float(rects[i].height)},
                            static_cast<float>(i < weights.size() ? weights[i] : 0.0)});
  return out;
}

// Score of a Haar window: the stage-sum confidence of the last stage (detectMultiScale3 with
// outputRejectLevels); windows are grouped with minNeighbors = 1 so weak ones still appear.
class HaarUpperBody final : public PeerDetector {
 public:
  explicit HaarUpperBody(cv::CascadeClassifier c) : cascade_(std::move(c)) {}
  const std::string& name() const override { return name_; }
  bool full_body() const override { return false; }
  std::vector<Detection> detect(const cv::Mat& bgr) override {
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::equalizeHist(grey, grey);
    std::vector<cv::Rect> rects;
    std::vector<int> levels;
    std::vector<double> weights;
    cascade_.detectMultiScale(grey, rects, levels, weights, 1.05, 1, 0, cv::Size(), cv::Size(), true);
    return detections(rects, weights);
  }

 private:
  cv::CascadeClassifier cascade_;
  std::string name_ = "OpenCV Haar upper body";
};

// HOG people detector with hitThreshold -0.5 (below the default 0) so the curve extends to
// higher FPPI; the SVM margin is the score; default mean-shift-free grouping.
class HogPeople final : public PeerDetector {
 public:
  HogPeople() { hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector()); }
  const std::string& name() const override { return name_; }
  bool full_body() const override { return true; }
  std::vector<Detection> detect(const cv::Mat& bgr) override {
    std::vector<cv::Rect> rects;
    std::vector<double> weights;
    hog_.detectMultiScale(bgr, rects, weights, -0.5, cv::Size(8, 8), cv::Size(16, 16), 1.05, 2.0);
    return detections(rects, weights);
  }

 private:
  cv::HOGDescriptor hog_;
  std::string name_ = "OpenCV HOG people";
};

}  // namespace

std::unique_ptr<PeerDetector> make_haar_upper_body(const std::string& cascade_xml, std::string* error) {
  cv::CascadeClassifier c;
  if (!c.load(cascade_xml)) {
    *error = "cannot load Haar cascade " + cascade_xml + " (Debian package opencv-data)";
    return nullptr;
  }
  return std::make_unique<HaarUpperBody>(std::move(c));
}

std::unique_ptr<PeerDetector> make_hog_people(std::string*) { return std::make_unique<HogPeople>(); }

}  // namespace ubd::eval
