// The runtime command's output on the shipped sample equals the native run's, on every build:
// CTest first runs `ubd detect --json` (test runtime_sample_detect; under qemu-user in the aarch64
// and armhf builds) on models/samples/pennfudan_FudanPed00047.ppm, then this test compares the JSON
// with tests/golden/runtime_sample.json, written by the native x86-64 build: the same boxes
// (coordinates within 0.01 px), detection scores within 0.01, the same pose labels and pose scores
// within 0.002 (the JSON prints 3, 4 and 4 decimals). Skips when run outside CTest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_data.h"

namespace {

struct Det {
  double x, y, w, h, score;
  std::string pose;
  std::vector<double> pose_scores;
};

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double number_after(const std::string& text, std::size_t from, const std::string& key, std::size_t* end) {
  const std::size_t k = text.find("\"" + key + "\": ", from);
  if (k == std::string::npos) {
    *end = std::string::npos;
    return 0;
  }
  const char* start = text.c_str() + k + key.size() + 4;
  char* stop = nullptr;
  const double v = std::strtod(start, &stop);
  *end = static_cast<std::size_t>(stop - text.c_str());
  return v;
}

// The detections of the single frame record (ubd's own, fixed JSON layout).
std::vector<Det> detections(const std::string& text) {
  std::vector<Det> out;
  const std::size_t list = text.find("\"detections\": [");
  if (list == std::string::npos) return out;
  std::size_t at = list;
  for (;;) {
    const std::size_t x = text.find("{\"x\": ", at);
    if (x == std::string::npos) break;
    Det d;
    std::size_t e = x;
    d.x = number_after(text, e, "x", &e);
    d.y = number_after(text, e, "y", &e);
    d.w = number_after(text, e, "w", &e);
    d.h = number_after(text, e, "h", &e);
    d.score = number_after(text, e, "score", &e);
    const std::size_t next = text.find("{\"x\": ", e);
    const std::size_t pose = text.find("\"pose\": {\"label\": \"", e);
    if (pose != std::string::npos && (next == std::string::npos || pose < next)) {
      const std::size_t l = pose + 19;
      d.pose = text.substr(l, text.find('"', l) - l);
      e = l;
      for (const char* k : {"N", "NE", "E", "SE", "S", "SW", "W", "NW"})
        d.pose_scores.push_back(number_after(text, e, k, &e));
    }
    out.push_back(d);
    at = e;
  }
  return out;
}

TEST(RuntimeSampleJson, SameBoxesScoresAndPosesAsTheNativeRun) {
  const char* produced = std::getenv("UBD_RUNTIME_JSON");
  if (produced == nullptr) GTEST_SKIP() << "run through CTest (test runtime_sample_detect writes the JSON)";
  const std::string got_text = slurp(produced);
  const std::string want_text = slurp(ubd::test::data_path("golden/runtime_sample.json"));
  ASSERT_FALSE(want_text.empty()) << "missing tests/golden/runtime_sample.json";
  ASSERT_FALSE(got_text.empty()) << "no JSON at " << produced;
  EXPECT_EQ(got_text.find("\"error\""), std::string::npos) << got_text;
  const std::vector<Det> got = detections(got_text), want = detections(want_text);
  ASSERT_FALSE(want.empty());
  ASSERT_EQ(got.size(), want.size()) << got_text;
  for (std::size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE("detection " + std::to_string(i));
    EXPECT_NEAR(got[i].x, want[i].x, 0.01);
    EXPECT_NEAR(got[i].y, want[i].y, 0.01);
    EXPECT_NEAR(got[i].w, want[i].w, 0.01);
    EXPECT_NEAR(got[i].h, want[i].h, 0.01);
    EXPECT_NEAR(got[i].score, want[i].score, 0.01);
    EXPECT_EQ(got[i].pose, want[i].pose);
    ASSERT_EQ(got[i].pose_scores.size(), want[i].pose_scores.size());
    for (std::size_t k = 0; k < want[i].pose_scores.size(); ++k)
      EXPECT_NEAR(got[i].pose_scores[k], want[i].pose_scores[k], 0.002) << "pose score " << k;
  }
}

}  // namespace
