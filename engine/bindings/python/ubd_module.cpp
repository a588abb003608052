// `import ubd`: the C API (engine/capi/ubd.h) for Python.
//
//   det = ubd.Detector("acfinria.ubm", pose_model="pose.ubm")
//   r = det.detect(frame)          # frame: H x W x 3 uint8 NumPy array (RGB; format="bgr" for OpenCV)
//   r.boxes (N x 4 float32: x, y, w, h), r.scores (N), r.poses (N names, "?" without pose model),
//   r.pose_ids (N int32, -1 = none), r.pose_scores (N x 8), r.upper_bodies (N x 4)
//
// The frame is read in place, never copied: rows may be any stride apart (crops, padded rows), but
// the pixels of a row must be packed (strides[1] == channels, strides[2] == 1). Anything else
// raises ubd.Error carrying the engine's status and message. detect() releases the GIL; one
// Detector runs one frame at a time (a lock serialises concurrent calls on the same object).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "engine/bindings/growing_detector.h"
#include "engine/capi/ubd.h"

namespace py = pybind11;

namespace {

PyObject* g_error_type = nullptr;  // ubd.Error (the module holds it)

[[noreturn]] void raise(ubd_status s, const std::string& detail) {
  std::string text = "ubd: ";
  if (!detail.empty()) text += detail + ": ";
  text += ubd_status_message(s);
  py::object e = py::reinterpret_borrow<py::object>(g_error_type)(text);
  e.attr("status") = static_cast<int>(s);
  PyErr_SetObject(g_error_type, e.ptr());
  throw py::error_already_set();
}

struct ModelDeleter {
  void operator()(ubd_model* m) const { ubd_model_close(m); }
};
using ModelPtr = std::unique_ptr<ubd_model, ModelDeleter>;

ModelPtr open_model(const std::string& path, int kind, const char* what) {
  ubd_model* m = nullptr;
  char why[256];
  const ubd_status s = ubd_model_open_file(path.c_str(), &m, why, sizeof why);
  if (s != UBD_OK) raise(s, std::string(what) + " " + path + (why[0] != 0 ? std::string(" (") + why + ")" : ""));
  ModelPtr p(m);
  if (ubd_model_kind_of(m) != kind) raise(UBD_BAD_ARGUMENT, path + " is not a " + what);
  return p;
}

struct Result {
  py::array_t<float> boxes, scores, upper_bodies, pose_scores;
  py::array_t<int> pose_ids;
  py::list poses;
  double detect_ms = 0, pose_ms = 0;
};

class PyDetector {
 public:
  PyDetector(const std::string& model_path, const py::object& pose_model_path, int max_width, int max_height,
             const py::object& isa) {
    if (!isa.is_none()) {
      const std::string name = py::cast<std::string>(isa);
      const ubd_status s = ubd_set_isa(name.c_str());
      if (s != UBD_OK) raise(s, "isa '" + name + "'");
    }
    model_ = open_model(model_path, UBD_MODEL_DETECTOR, "detector model");
    if (!pose_model_path.is_none())
      pose_ = open_model(py::cast<std::string>(pose_model_path), UBD_MODEL_POSE, "pose model");
    std::string error;
    const ubd_status s = fit(max_width, max_height, &error);
    if (s != UBD_OK) raise(s, error);
  }
  PyDetector(const PyDetector&) = delete;
  PyDetector& operator=(const PyDetector&) = delete;

  Result detect(const py::array& frame, const std::string& format) {
    ubd_image image{};
    image.format = parse_format(format);
    const int want_channels = image.format == UBD_PIXEL_GRAY8 ? 1 : (image.format <= UBD_PIXEL_BGR8 ? 3 : 4);
    if (!frame.dtype().is(py::dtype::of<std::uint8_t>()))
      raise(UBD_BAD_PIXEL_FORMAT, "frame dtype is " + py::str(frame.dtype()).cast<std::string>() + ", not uint8");
    const bool gray_2d = want_channels == 1 && frame.ndim() == 2;
    if (!gray_2d && (frame.ndim() != 3 || frame.shape(2) != want_channels))
      raise(UBD_BAD_PIXEL_FORMAT,
            "frame shape must be (H, W, " + std::to_string(want_channels) + ") for '" + format + "', got " +
                py::str(py::cast(std::vector<py::ssize_t>(frame.shape(), frame.shape() + frame.ndim())))
                    .cast<std::string>());
    if (frame.shape(0) <= 0 || frame.shape(1) <= 0) raise(UBD_BAD_IMAGE_SIZE, "empty frame");
    if (frame.shape(0) > (1 << 30) || frame.shape(1) > (1 << 30)) raise(UBD_BAD_IMAGE_SIZE, "frame too large");
    image.height = static_cast<int>(frame.shape(0));
    image.width = static_cast<int>(frame.shape(1));
    if ((!gray_2d && frame.strides(2) != 1) || frame.strides(1) != want_channels)
      raise(UBD_BAD_PIXEL_FORMAT, "the pixels of a row must be packed (strides[1] == " + std::to_string(want_channels) +
                                      ", strides[2] == 1; np.ascontiguousarray(frame) makes such a copy)");
    if (frame.strides(0) < 0) raise(UBD_BAD_STRIDE, "negative row stride (a flipped view)");
    image.stride = frame.strides(0);
    image.data = static_cast<const std::uint8_t*>(frame.data());

    // The GIL is released before the lock is taken (a thread holding the lock must be able to
    // get the GIL back), and nothing below touches Python until it is held again.
    int count = 0;
    ubd_status s = UBD_OK;
    std::string fit_error;
    std::vector<ubd_detection> kept;
    double detect_ms = 0, pose_ms = 0;
    {
      py::gil_scoped_release unlocked;
      std::lock_guard<std::mutex> lock(mutex_);
      if (!detector_.holds(image.width, image.height))
        s = fit(std::max(image.width, detector_.max_width()), std::max(image.height, detector_.max_height()),
                &fit_error);
      if (s == UBD_OK) s = detector_.detect(image, &count);
      if (s == UBD_OK) kept.assign(detector_.found().begin(), detector_.found().begin() + count);
      detect_ms = ubd_detector_last_detect_ms(detector_.get());
      pose_ms = ubd_detector_last_pose_ms(detector_.get());
    }
    if (s != UBD_OK) raise(s, fit_error.empty() ? "detect" : fit_error);
    Result r;
    const auto n = static_cast<py::ssize_t>(count);
    r.boxes = py::array_t<float>({n, py::ssize_t{4}});
    r.upper_bodies = py::array_t<float>({n, py::ssize_t{4}});
    r.scores = py::array_t<float>(n);
    r.pose_scores = py::array_t<float>({n, py::ssize_t{UBD_POSE_CLASS_COUNT}});
    r.pose_ids = py::array_t<int>(n);
    auto boxes = r.boxes.mutable_unchecked<2>();
    auto ubs = r.upper_bodies.mutable_unchecked<2>();
    auto scores = r.scores.mutable_unchecked<1>();
    auto pscores = r.pose_scores.mutable_unchecked<2>();
    auto ids = r.pose_ids.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) {
      const ubd_detection& d = kept[static_cast<std::size_t>(i)];
      const float b[4] = {d.box.x, d.box.y, d.box.w, d.box.h};
      const float u[4] = {d.upper_body.x, d.upper_body.y, d.upper_body.w, d.upper_body.h};
      for (int k = 0; k < 4; ++k) boxes(i, k) = b[k], ubs(i, k) = u[k];
      scores(i) = d.score;
      for (int k = 0; k < UBD_POSE_CLASS_COUNT; ++k) pscores(i, k) = d.pose_scores[k];
      ids(i) = d.pose;
      r.poses.append(ubd_pose_name(d.pose));
    }
    r.detect_ms = detect_ms;
    r.pose_ms = pose_ms;
    return r;
  }

  int max_width() const { return detector_.max_width(); }
  int max_height() const { return detector_.max_height(); }
  bool has_pose() const { return pose_ != nullptr; }

 private:
  static ubd_pixel_format parse_format(const std::string& f) {
    if (f == "rgb") return UBD_PIXEL_RGB8;
    if (f == "bgr") return UBD_PIXEL_BGR8;
    if (f == "rgba") return UBD_PIXEL_RGBA8;
    if (f == "bgra") return UBD_PIXEL_BGRA8;
    if (f == "gray") return UBD_PIXEL_GRAY8;
    raise(UBD_BAD_PIXEL_FORMAT, "format '" + f + "' (rgb, bgr, rgba, bgra, gray)");
  }

  // (Re)builds the detector for frames up to w x h: one allocation, at construction or when a
  // larger frame arrives.
  // No Python calls: runs without the GIL.
  ubd_status fit(int w, int h, std::string* error) {
    const ubd_status s = detector_.fit(model_.get(), pose_.get(), w, h);
    if (s != UBD_OK) *error = "detector for " + std::to_string(w) + "x" + std::to_string(h) + " frames";
    return s;
  }

  ModelPtr model_;
  ModelPtr pose_;
  ubd::bindings::GrowingDetector detector_;  // after the models: ends before they close
  std::mutex mutex_;
};

}  // namespace

PYBIND11_MODULE(ubd, m) {
  m.doc() = "ubd: upper-body detection and 8-way orientation (C API binding)";
  g_error_type = PyErr_NewExceptionWithDoc("ubd.Error", "An engine status other than ok (.status: the ubd_status code)",
                                           PyExc_ValueError, nullptr);
  m.attr("Error") = py::reinterpret_borrow<py::object>(g_error_type);
  m.attr("__version__") = ubd_version();
  m.attr("POSES") = py::make_tuple("N", "NE", "E", "SE", "S", "SW", "W", "NW");

  py::class_<Result>(m, "Result", "Detections of one frame, best score first")
      .def_readonly("boxes", &Result::boxes, "N x 4 float32 (x, y, w, h), the detector's windows")
      .def_readonly("scores", &Result::scores, "N float32 cascade scores")
      .def_readonly("upper_bodies", &Result::upper_bodies, "N x 4 float32, the squares the pose is read from")
      .def_readonly("poses", &Result::poses, "N orientation names ('?' when not classified)")
      .def_readonly("pose_ids", &Result::pose_ids, "N int32 indices into ubd.POSES (-1 when not classified)")
      .def_readonly("pose_scores", &Result::pose_scores, "N x 8 float32 class scores")
      .def_readonly("detect_ms", &Result::detect_ms)
      .def_readonly("pose_ms", &Result::pose_ms)
      .def("__len__", [](const Result& r) { return py::len(r.poses); })
      .def("__repr__",
           [](const Result& r) { return "<ubd.Result " + std::to_string(py::len(r.poses)) + " detections>"; });

  py::class_<PyDetector>(m, "Detector")
      .def(py::init<const std::string&, const py::object&, int, int, const py::object&>(), py::arg("model_path"),
           py::arg("pose_model") = py::none(), py::arg("max_width") = 640, py::arg("max_height") = 480,
           py::arg("isa") = py::none(),
           "Opens the detector blob (and the optional pose blob) and sizes the detector for frames up to "
           "max_width x max_height (larger frames re-size it once). isa forces the kernels process-wide.")
      .def("detect", &PyDetector::detect, py::arg("frame"), py::arg("format") = "rgb",
           "Detects on an H x W x 3 (x 4 for rgba/bgra, H x W for gray) uint8 array, read in place.")
      .def_property_readonly("max_width", &PyDetector::max_width)
      .def_property_readonly("max_height", &PyDetector::max_height)
      .def_property_readonly("has_pose", &PyDetector::has_pose);

  m.def("active_isa", &ubd_active_isa, "Name of the kernels' ISA in use");
}
