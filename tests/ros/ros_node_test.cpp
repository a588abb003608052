// Integration test of ubd_node against a real roscore (tests/ros/run_ros_node_test.sh starts both):
// publishes the frames of a video as bgr8 images, one at a time, and requires for every frame an
// ubd_msgs/UpperBodies with the frame's stamp whose boxes and scores equal what the C++ API
// (ubd::Detector) gives on the same frame; checks the annotated image; reports the latency from
// publishing an image to receiving its detections.
// Usage: ros_node_test VIDEO MODEL.ubm [MAX_FRAMES]
#include <ros/ros.h>
#include <image_transport/image_transport.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/detect/detector.h"
#include "platform/clock.h"
#include "platform/file_map.h"
#include "ubd_msgs/UpperBodies.h"

namespace {

ubd_msgs::UpperBodies g_last;
bool g_have = false;
int g_annotated = 0;
sensor_msgs::Image g_annotated_last;

void on_bodies(const ubd_msgs::UpperBodies::ConstPtr& m) {
  g_last = *m;
  g_have = true;
}

void on_annotated(const sensor_msgs::ImageConstPtr& m) {
  ++g_annotated;
  g_annotated_last = *m;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "ubd_node_test", ros::init_options::AnonymousName);
  if (argc < 3) {
    std::fprintf(stderr, "usage: ros_node_test VIDEO MODEL.ubm [MAX_FRAMES]\n");
    return 2;
  }
  const int max_frames = argc > 3 ? std::atoi(argv[3]) : 0;
  cv::VideoCapture video(argv[1]);
  if (!video.isOpened()) {
    std::fprintf(stderr, "cannot open %s\n", argv[1]);
    return 1;
  }
  ubd::MappedFile file;
  ubd::DetectorModel model;
  if (!file.open(argv[2]) || model.open(file.data(), file.size()) != ubd::Status::kOk) {
    std::fprintf(stderr, "cannot open model %s\n", argv[2]);
    return 1;
  }
  const int w = static_cast<int>(video.get(cv::CAP_PROP_FRAME_WIDTH));
  const int h = static_cast<int>(video.get(cv::CAP_PROP_FRAME_HEIGHT));
  std::vector<std::uint8_t> arena(ubd::Detector::arena_bytes(model, w, h));
  ubd::Detector reference;
  if (reference.init(model, w, h, arena.data(), arena.size()) != ubd::Status::kOk) {
    std::fprintf(stderr, "reference detector init failed for %dx%d\n", w, h);
    return 1;
  }

  ros::NodeHandle nh;
  image_transport::ImageTransport it(nh);
  image_transport::Publisher images = it.advertise("image", 1);
  const bool nodelay = std::getenv("UBD_ROS_TEST_NAGLE") == nullptr;  // set: measure without TCP_NODELAY
  ros::Subscriber results = nh.subscribe("upper_bodies", 100, &on_bodies,
                                         nodelay ? ros::TransportHints().tcpNoDelay() : ros::TransportHints());
  image_transport::Subscriber annotated = it.subscribe("image_annotated", 1, &on_annotated);
  const double connect_deadline = ubd::monotonic_ms() + 30000;
  while (ros::ok() &&
         (images.getNumSubscribers() == 0 || results.getNumPublishers() == 0 || annotated.getNumPublishers() == 0)) {
    if (ubd::monotonic_ms() > connect_deadline) {
      std::fprintf(stderr, "ubd_node did not connect within 30 s (subscribers %u, publishers %u)\n",
                   images.getNumSubscribers(), results.getNumPublishers());
      return 1;
    }
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }

  cv::Mat frame;
  int frames = 0, answered = 0, mismatched = 0, total_boxes = 0, oriented = 0;
  std::vector<double> latency, detect_ms, pose_ms, transport_in;
  while ((max_frames <= 0 || frames < max_frames) && video.read(frame)) {
    sensor_msgs::Image msg;
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = "camera";
    msg.width = static_cast<std::uint32_t>(frame.cols);
    msg.height = static_cast<std::uint32_t>(frame.rows);
    msg.encoding = sensor_msgs::image_encodings::BGR8;
    msg.step = static_cast<std::uint32_t>(frame.cols * 3);
    msg.data.resize(static_cast<std::size_t>(msg.step) * frame.rows);
    for (int y = 0; y < frame.rows; ++y)
      std::copy(frame.ptr(y), frame.ptr(y) + msg.step, msg.data.data() + static_cast<std::size_t>(y) * msg.step);
    // The C++ API on the same frame (before publishing: the latency is the node's alone).
    ubd::Detections want;
    const ubd::ImageView view{frame.data, frame.cols, frame.rows, static_cast<std::ptrdiff_t>(frame.step),
                              ubd::PixelFormat::kBgr8};
    if (reference.detect(view, &want) != ubd::Status::kOk) {
      std::fprintf(stderr, "frame %d: reference detect failed\n", frames);
      return 1;
    }

    g_have = false;
    const double sent = ubd::monotonic_ms();
    images.publish(msg);
    ++frames;

    const double deadline = sent + 10000;
    bool got = false;
    double received = 0;
    while (ros::ok() && ubd::monotonic_ms() < deadline) {
      ros::spinOnce();
      if (g_have && g_last.header.stamp == msg.header.stamp) {
        got = true;
        received = ubd::monotonic_ms();
        break;
      }
      ros::WallDuration(0.0002).sleep();
    }
    if (!got) {
      std::fprintf(stderr, "frame %d: no UpperBodies within 10 s\n", frames);
      continue;
    }
    ++answered;
    latency.push_back(received - sent);
    detect_ms.push_back(g_last.detect_ms);
    pose_ms.push_back(g_last.pose_ms);
    transport_in.push_back((g_last.received - msg.header.stamp).toSec() * 1e3);
    bool same = static_cast<int>(g_last.bodies.size()) == want.count;
    for (int i = 0; same && i < want.count; ++i) {
      const ubd_msgs::UpperBody& b = g_last.bodies[static_cast<std::size_t>(i)];
      const ubd::Detection& d = want.items[i];
      same = std::fabs(b.box_x - d.box.x) <= 1e-3f && std::fabs(b.box_y - d.box.y) <= 1e-3f &&
             std::fabs(b.box_width - d.box.w) <= 1e-3f && std::fabs(b.box_height - d.box.h) <= 1e-3f &&
             std::fabs(b.score - d.score) <= 1e-4f * std::max(1.0f, std::fabs(d.score)) && b.orientation >= -1 &&
             b.orientation < 8;
      if (b.orientation >= 0) ++oriented;
    }
    total_boxes += want.count;
    if (!same) {
      ++mismatched;
      std::fprintf(stderr, "frame %d: node gave %zu bodies, the C++ API %d (or different boxes)\n", frames,
                   g_last.bodies.size(), want.count);
    }
  }
  // The last annotated image (published after the detections) may still be in flight.
  for (int i = 0; i < 200 && g_annotated == 0; ++i) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  std::printf(
      "ros_node_test: %d frames (%dx%d) published, %d answered, %d differ from the C++ API; %d upper bodies, "
      "%d with an orientation; %d annotated images\n",
      frames, w, h, answered, mismatched, total_boxes, oriented, g_annotated);
  std::printf(
      "latency image -> detections: median %.2f ms, p95 %.2f ms, max %.2f ms (medians: image to the node's "
      "callback %.2f ms, detection %.2f ms, orientation %.2f ms)\n",
      percentile(latency, 0.5), percentile(latency, 0.95), percentile(latency, 1.0), percentile(transport_in, 0.5),
      percentile(detect_ms, 0.5), percentile(pose_ms, 0.5));
  bool ok = frames > 0 && answered == frames && mismatched == 0 && total_boxes > 0 && oriented > 0 && g_annotated > 0;
  if (g_annotated > 0 && (g_annotated_last.width != static_cast<std::uint32_t>(w) ||
                          g_annotated_last.height != static_cast<std::uint32_t>(h))) {
    std::fprintf(stderr, "annotated image is %ux%u\n", g_annotated_last.width, g_annotated_last.height);
    ok = false;
  }
  std::printf("ros_node_test: %s\n", ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
