// DPM peer: OpenCV contrib's cv::dpm::DPMDetector with the INRIA person model.
//
// Why dlopen: the build links only the OpenCV components models/CMakeLists.txt lists, and
// opencv_dpm is not among them. The one non-virtual entry point, DPMDetector::create, is
// resolved from libopencv_dpm at run time; everything else goes through the vtable. If the
// library is missing the peer reports it and the evaluation runs without it.
#include <dlfcn.h>

#include <opencv2/dpm.hpp>

#include "models/eval/peer_detectors.h"

namespace ubd::eval {
namespace {

using CreateFn = cv::Ptr<cv::dpm::DPMDetector> (*)(const std::vector<std::string>&, const std::vector<std::string>&);
constexpr const char* kCreateSymbol =
    "_ZN2cv3dpm11DPMDetector6createERKSt6vectorINSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEESaIS8_EESC_";

class DpmPerson final : public PeerDetector {
 public:
  explicit DpmPerson(cv::Ptr<cv::dpm::DPMDetector> d) : dpm_(std::move(d)) {}
  const std::string& name() const override { return name_; }
  bool full_body() const override { return true; }
  std::vector<Detection> detect(const cv::Mat& bgr) override {
    std::vector<cv::dpm::DPMDetector::ObjectDetection> found;
    cv::Mat copy = bgr.clone();  // detect() takes a non-const reference
    dpm_->detect(copy, found);
    std::vector<Detection> out;
    for (const auto& f : found)
      out.push_back(
          Detection{Box{float(f.rect.x), float(f.rect.y), float(f.rect.width), float(f.rect.height)}, f.score});
    return out;
  }

 private:
  cv::Ptr<cv::dpm::DPMDetector> dpm_;
  std::string name_ = "OpenCV DPM person";
};

}  // namespace

std::unique_ptr<PeerDetector> make_dpm_person(const std::string& model_xml, std::string* error) {
  void* lib = dlopen("libopencv_dpm.so.406", RTLD_NOW | RTLD_GLOBAL);
  if (lib == nullptr) lib = dlopen("libopencv_dpm.so", RTLD_NOW | RTLD_GLOBAL);
  if (lib == nullptr) {
    *error = std::string("cannot load libopencv_dpm (libopencv-contrib-dev): ") + dlerror();
    return nullptr;
  }
  auto create = reinterpret_cast<CreateFn>(dlsym(lib, kCreateSymbol));
  if (create == nullptr) {
    *error = "libopencv_dpm has no DPMDetector::create";
    return nullptr;
  }
  cv::Ptr<cv::dpm::DPMDetector> d = create({model_xml}, {"person"});
  if (!d || d->isEmpty()) {
    *error = "cannot load DPM model " + model_xml;
    return nullptr;
  }
  return std::make_unique<DpmPerson>(std::move(d));
}

}  // namespace ubd::eval
