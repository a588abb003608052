// ubd_node: the ROS 1 face of ubd (Debian's roscpp, image_transport, cv_bridge; the C API inside).
//
//   subscribes  image                  (sensor_msgs/Image; rgb8, bgr8, rgba8, bgra8 and mono8 are
//                                       read in place, other encodings go through cv_bridge to bgr8)
//   publishes   upper_bodies           (ubd_msgs/UpperBodies, the image's header, one per image)
//               image_annotated        (sensor_msgs/Image, ~annotate:=true: boxes coloured by orientation)
//   parameters  ~model       detector blob (default: the installed acfinria.ubm)
//               ~pose_model  orientation blob (default: the installed pose.ubm; "" = no orientation)
//               ~isa         "" (best available) or scalar, sse41, avx2, avx512, neon
//               ~max_width, ~max_height   the detector's size (default 640 x 480; a larger image
//                            re-sizes it once, with a warning)
//               ~queue_size  image queue (default 1: the newest image, older ones dropped when the
//                            detector is slower than the camera)
//               ~annotate    publish image_annotated (default false)
//               ~tcp_nodelay TCP_NODELAY on the image subscription (default true; subscribers of
//                            upper_bodies ask for it themselves: ros::TransportHints().tcpNoDelay())
//
// One detector for the node's lifetime, in one arena allocated at start-up; ubd_detect() never
// allocates. The output message and the annotated image are members reused from image to image
// (their buffers keep their capacity); roscpp's own (de)serialisation of each message is outside
// ubd's control.
#include <ros/ros.h>
#include <cv_bridge/cv_bridge.h>
#include <image_transport/image_transport.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/bindings/growing_detector.h"
#include "engine/capi/ubd.h"
#include "ubd_msgs/UpperBodies.h"

// Linked in only by the test build (ubd_node_counted, tests/support/alloc_counter.cpp): heap
// allocations of the callback's thread, so that the test can report them per image.
extern "C" std::size_t ubd_test_thread_allocation_count(void) __attribute__((weak));

#ifndef UBD_DEFAULT_MODEL_DIR
#define UBD_DEFAULT_MODEL_DIR "/usr/share/ubd/models"
#endif

namespace {

// Colour per orientation (N..NW), and grey for unknown.
const std::uint8_t kColours[9][3] = {{255, 0, 0},   {255, 128, 0}, {255, 255, 0}, {0, 255, 0},    {0, 255, 255},
                                     {0, 128, 255}, {0, 0, 255},   {255, 0, 255}, {160, 160, 160}};

class UbdNode {
 public:
  explicit UbdNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : it_(nh) {
    std::string model_path, pose_path, isa;
    pnh.param<std::string>("model", model_path, UBD_DEFAULT_MODEL_DIR "/acfinria.ubm");
    pnh.param<std::string>("pose_model", pose_path, UBD_DEFAULT_MODEL_DIR "/pose.ubm");
    pnh.param<std::string>("isa", isa, "");
    pnh.param("max_width", max_width_, 640);
    pnh.param("max_height", max_height_, 480);
    pnh.param("annotate", annotate_, false);
    int queue = 1;
    pnh.param("queue_size", queue, 1);

    if (!isa.empty() && ubd_set_isa(isa.c_str()) != UBD_OK) {
      ROS_FATAL("ubd: isa '%s' unknown or not available here", isa.c_str());
      ok_ = false;
      return;
    }
    char why[256];
    ubd_status s = ubd_model_open_file(model_path.c_str(), &model_, why, sizeof why);
    if (s != UBD_OK || ubd_model_kind_of(model_) != UBD_MODEL_DETECTOR) {
      ROS_FATAL("ubd: detector model %s: %s %s", model_path.c_str(), ubd_status_message(s), why);
      ok_ = false;
      return;
    }
    if (!pose_path.empty()) {
      s = ubd_model_open_file(pose_path.c_str(), &pose_, why, sizeof why);
      if (s != UBD_OK || ubd_model_kind_of(pose_) != UBD_MODEL_POSE) {
        ROS_FATAL("ubd: pose model %s: %s %s", pose_path.c_str(), ubd_status_message(s), why);
        ok_ = false;
        return;
      }
    }
    if (!fit(max_width_, max_height_)) {
      ok_ = false;
      return;
    }
    out_.bodies.reserve(detector_.found().size());
    publisher_ = nh.advertise<ubd_msgs::UpperBodies>("upper_bodies", 10);
    if (annotate_) annotated_publisher_ = it_.advertise("image_annotated", 1);
    // TCP_NODELAY on the image connection: without it Nagle's algorithm holds the last segment of
    // each image back until the previous one is acknowledged.
    bool nodelay = true;
    pnh.param("tcp_nodelay", nodelay, true);
    const image_transport::TransportHints hints("raw",
                                                nodelay ? ros::TransportHints().tcpNoDelay() : ros::TransportHints());
    subscriber_ = it_.subscribe("image", static_cast<std::uint32_t>(std::max(queue, 1)), &UbdNode::on_image, this,
                                hints);
    ROS_INFO("ubd: %s%s%s, isa %s, %dx%d, queue %d", model_path.c_str(), pose_ == nullptr ? "" : " + ",
             pose_path.c_str(), ubd_active_isa(), max_width_, max_height_, queue);
  }
  ~UbdNode() {
    if (ubd_test_thread_allocation_count != nullptr)
      std::printf(
          "ubd_node allocations on the callback thread over %d images: %zu during ubd_detect, %zu in the whole "
          "callbacks (%.1f per image: message filling, publishing)\n",
          counted_images_, detect_allocations_, callback_allocations_,
          counted_images_ > 0 ? static_cast<double>(callback_allocations_) / counted_images_ : 0.0);
    detector_.reset();
    ubd_model_close(pose_);
    ubd_model_close(model_);
  }
  UbdNode(const UbdNode&) = delete;
  UbdNode& operator=(const UbdNode&) = delete;
  bool ok() const { return ok_; }

 private:
  bool fit(int w, int h) {
    const ubd_status s = detector_.fit(model_, pose_, w, h);
    if (s != UBD_OK) ROS_ERROR("ubd: detector for %dx%d images: %s", w, h, ubd_status_message(s));
    return s == UBD_OK;
  }

  static bool native_format(const std::string& enc, ubd_pixel_format* f) {
    namespace e = sensor_msgs::image_encodings;
    if (enc == e::RGB8) *f = UBD_PIXEL_RGB8;
    else if (enc == e::BGR8) *f = UBD_PIXEL_BGR8;
    else if (enc == e::RGBA8) *f = UBD_PIXEL_RGBA8;
    else if (enc == e::BGRA8) *f = UBD_PIXEL_BGRA8;
    else if (enc == e::MONO8) *f = UBD_PIXEL_GRAY8;
    else return false;
    return true;
  }

  static std::size_t allocations() {
    return ubd_test_thread_allocation_count != nullptr ? ubd_test_thread_allocation_count() : 0;
  }

  void on_image(const sensor_msgs::ImageConstPtr& msg) {
    const std::size_t callback_start = allocations();
    handle(msg);
    callback_allocations_ += allocations() - callback_start;
    ++counted_images_;
  }

  void handle(const sensor_msgs::ImageConstPtr& msg) {
    out_.received = ros::Time::now();
    ubd_image image{};
    cv_bridge::CvImageConstPtr converted;  // only for encodings the engine does not read
    if (native_format(msg->encoding, &image.format)) {
      image.data = msg->data.data();
      image.width = static_cast<int>(msg->width);
      image.height = static_cast<int>(msg->height);
      image.stride = static_cast<std::ptrdiff_t>(msg->step);
      if (msg->data.size() < static_cast<std::size_t>(msg->step) * msg->height) {
        ROS_WARN_THROTTLE(5, "ubd: image data shorter than step x height: skipped");
        return;
      }
    } else {
      try {
        converted = cv_bridge::toCvShare(msg, sensor_msgs::image_encodings::BGR8);
      } catch (const cv_bridge::Exception& e) {
        ROS_WARN_THROTTLE(5, "ubd: encoding %s: %s", msg->encoding.c_str(), e.what());
        return;
      }
      image.data = converted->image.data;
      image.width = converted->image.cols;
      image.height = converted->image.rows;
      image.stride = static_cast<std::ptrdiff_t>(converted->image.step);
      image.format = UBD_PIXEL_BGR8;
    }
    if (!detector_.holds(image.width, image.height)) {
      ROS_WARN("ubd: %dx%d image larger than the detector's %dx%d: re-sizing it", image.width, image.height,
               detector_.max_width(), detector_.max_height());
      if (!fit(std::max(image.width, detector_.max_width()), std::max(image.height, detector_.max_height()))) return;
    }
    int count = 0;
    const std::size_t detect_start = allocations();
    const ubd_status s = detector_.detect(image, &count);
    detect_allocations_ += allocations() - detect_start;
    out_.header = msg->header;
    out_.bodies.resize(s == UBD_OK ? static_cast<std::size_t>(count) : 0);
    if (s != UBD_OK && s != UBD_FRAME_TOO_SMALL)
      ROS_WARN_THROTTLE(5, "ubd: %dx%d %s image: %s", image.width, image.height, msg->encoding.c_str(),
                        ubd_status_message(s));
    for (std::size_t i = 0; i < out_.bodies.size(); ++i) {
      const ubd_detection& d = detector_.found()[i];
      ubd_msgs::UpperBody& b = out_.bodies[i];
      b.x = d.upper_body.x;
      b.y = d.upper_body.y;
      b.width = d.upper_body.w;
      b.height = d.upper_body.h;
      b.score = d.score;
      b.box_x = d.box.x;
      b.box_y = d.box.y;
      b.box_width = d.box.w;
      b.box_height = d.box.h;
      b.orientation = static_cast<std::int8_t>(d.pose);
      b.orientation_name = ubd_pose_name(d.pose);
      std::copy(d.pose_scores, d.pose_scores + UBD_POSE_CLASS_COUNT, b.orientation_scores.begin());
    }
    out_.detect_ms = static_cast<float>(ubd_detector_last_detect_ms(detector_.get()));
    out_.pose_ms = static_cast<float>(ubd_detector_last_pose_ms(detector_.get()));
    publisher_.publish(out_);
    if (annotate_ && annotated_publisher_.getNumSubscribers() > 0) publish_annotated(image, *msg);
  }

  // The image as rgb8/bgr8/... with a 2-pixel frame per upper body, into the reused message.
  void publish_annotated(const ubd_image& image, const sensor_msgs::Image& in) {
    const int bpp = image.format == UBD_PIXEL_GRAY8 ? 1 : (image.format <= UBD_PIXEL_BGR8 ? 3 : 4);
    annotated_.header = in.header;
    annotated_.width = static_cast<std::uint32_t>(image.width);
    annotated_.height = static_cast<std::uint32_t>(image.height);
    annotated_.encoding = bpp == 1                          ? sensor_msgs::image_encodings::MONO8
                          : image.format == UBD_PIXEL_RGB8  ? sensor_msgs::image_encodings::RGB8
                          : image.format == UBD_PIXEL_RGBA8 ? sensor_msgs::image_encodings::RGBA8
                          : image.format == UBD_PIXEL_BGRA8 ? sensor_msgs::image_encodings::BGRA8
                                                            : sensor_msgs::image_encodings::BGR8;
    annotated_.is_bigendian = 0;
    annotated_.step = static_cast<std::uint32_t>(image.width * bpp);
    annotated_.data.resize(static_cast<std::size_t>(annotated_.step) * image.height);
    for (int y = 0; y < image.height; ++y)
      std::copy(image.data + y * image.stride, image.data + y * image.stride + annotated_.step,
                annotated_.data.data() + static_cast<std::size_t>(y) * annotated_.step);
    const bool rgb_order = image.format == UBD_PIXEL_RGB8 || image.format == UBD_PIXEL_RGBA8;
    for (const ubd_msgs::UpperBody& b : out_.bodies) {
      const std::uint8_t* c = kColours[b.orientation >= 0 && b.orientation < 8 ? b.orientation : 8];
      const int x0 = std::max(0, static_cast<int>(b.x)), y0 = std::max(0, static_cast<int>(b.y));
      const int x1 = std::min(image.width - 1, static_cast<int>(b.x + b.width));
      const int y1 = std::min(image.height - 1, static_cast<int>(b.y + b.height));
      auto put = [&](int x, int y) {
        std::uint8_t* p = annotated_.data.data() + static_cast<std::size_t>(y) * annotated_.step +
                          static_cast<std::size_t>(x) * bpp;
        if (bpp == 1) {
          p[0] = 255;
          return;
        }
        p[0] = c[rgb_order ? 0 : 2];
        p[1] = c[1];
        p[2] = c[rgb_order ? 2 : 0];
      };
      for (int t = 0; t < 2; ++t) {
        for (int x = x0; x <= x1; ++x) {
          if (y0 + t <= y1) put(x, y0 + t);
          if (y1 - t >= y0) put(x, y1 - t);
        }
        for (int y = y0; y <= y1; ++y) {
          if (x0 + t <= x1) put(x0 + t, y);
          if (x1 - t >= x0) put(x1 - t, y);
        }
      }
    }
    annotated_publisher_.publish(annotated_);
  }

  image_transport::ImageTransport it_;
  image_transport::Subscriber subscriber_;
  image_transport::Publisher annotated_publisher_;
  ros::Publisher publisher_;
  ubd_model* model_ = nullptr;
  ubd_model* pose_ = nullptr;
  ubd::bindings::GrowingDetector detector_;
  ubd_msgs::UpperBodies out_;
  sensor_msgs::Image annotated_;
  int max_width_ = 640;  // the size the detector is first built for (it grows for larger images)
  int max_height_ = 480;
  bool annotate_ = false;
  bool ok_ = true;
  int counted_images_ = 0;
  std::size_t detect_allocations_ = 0;
  std::size_t callback_allocations_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "ubd");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  UbdNode node(nh, pnh);
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}
