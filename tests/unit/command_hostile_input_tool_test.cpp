// The commands (`ubd`, `ubd-offline import-toolbox`) on hostile inputs and interrupted runs, through
// the built executables: each failure is one line on stderr and a non-zero exit status (never an
// abort or a hang), inputs are never written over, and outputs are complete or absent. One test
// per row of the reliability table in the README.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tests/support/built_commands.h"
#include "tests/support/test_data.h"
#include "tests/support/temp_path.h"

namespace {

using ubd::test::built_bin_dir;
using ubd::test::count_of;
using ubd::test::file_exists;
using ubd::test::slurp;

void spit(const std::string& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

struct Result {
  int status = -1;  // exit status; 128 + N when killed by signal N
  std::string err;  // stderr
  double seconds = 0;
};

// Runs a shell command line with a 120 s guard (a hang fails the test instead of the suite).
Result run(const std::string& cmd) {
  const auto t0 = std::chrono::steady_clock::now();
  Result r;
  r.status = ubd::test::run_shell("timeout -s KILL 120 sh -c '" + cmd + "'", ubd::test::temp_path("hostile"), nullptr,
                                  &r.err);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// stderr lines that contain `what`: exactly one, and nothing that looks like a crash.
void expect_one_line(const Result& r, const std::string& what) {
  EXPECT_EQ(count_of(r.err, what), 1) << r.err;
  const std::size_t at = r.err.find(what);
  if (at != std::string::npos) {
    const std::size_t begin = r.err.rfind('\n', at);
    const std::size_t end = r.err.find('\n', at);
    EXPECT_NE(end, std::string::npos) << "line not terminated: " << r.err;
    (void)begin;
  }
  for (const char* crash : {"terminate called", "Aborted", "Segmentation", "core dumped", "OpenCV("})
    EXPECT_EQ(r.err.find(crash), std::string::npos) << r.err;
  EXPECT_NE(r.status, 134);
  EXPECT_NE(r.status, 139);
}

// A JSON array as ubd writes it: '[' ... ']' with balanced brackets outside strings.
bool valid_json_array(const std::string& t) {
  std::size_t b = t.find_first_not_of(" \n");
  std::size_t e = t.find_last_not_of(" \n");
  if (b == std::string::npos || t[b] != '[' || t[e] != ']') return false;
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = b; i <= e; ++i) {
    const char c = t[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') ++depth;
    else if (c == ']' || c == '}') {
      if (--depth < 0) return false;
      if (depth == 0 && i != e) return false;
    }
  }
  return depth == 0 && !in_string;
}

// Files in `dir` whose name contains ".ubd-" (an output's temporary file).
int temp_files(const std::string& dir) {
  int n = 0;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d))
      if (std::strstr(e->d_name, ".ubd-") != nullptr) ++n;
    closedir(d);
  }
  return n;
}

std::uint32_t crc(const std::string& s, std::size_t from) {
  return static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const Bytef*>(s.data() + from), static_cast<uInt>(s.size() - from)));
}
void put_be32(std::string* s, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) (*s)[at + k] = static_cast<char>((v >> (24 - 8 * k)) & 0xFF);
}

// A PNG of only a signature, IHDR claiming w x h, and IEND: 57 bytes.
std::string png_header_only(std::uint32_t w, std::uint32_t h) {
  std::string s("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr("\0\0\0\x0dIHDR", 8);
  ihdr += std::string(13, '\0');
  put_be32(&ihdr, 8, w);
  put_be32(&ihdr, 12, h);
  ihdr[16] = 8;  // bit depth
  ihdr[17] = 2;  // RGB
  ihdr += std::string(4, '\0');
  put_be32(&ihdr, 21, crc(ihdr.substr(4, 17), 0));
  std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return s + ihdr + iend;
}

class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    ubd_ = built_bin_dir() + "/ubd";
    offline_ = built_bin_dir() + "/ubd-offline";
    if (!file_exists(ubd_)) GTEST_SKIP() << "ubd executable not built at " << ubd_;
    dir_ = ubd::test::temp_path("hostile");
    std::system(("rm -rf " + dir_ + " && mkdir -p " + dir_).c_str());
    sample_ = ubd::test::data_path("../models/samples/pennfudan_FudanPed00047.jpg");
    good_ = dir_ + "/good.jpg";
    spit(good_, slurp(sample_));
    ASSERT_FALSE(slurp(good_).empty());
  }
  void TearDown() override {
    if (!dir_.empty() && !HasFailure()) std::system(("rm -rf " + dir_).c_str());
  }
  std::string video(const std::string& name, int frames, int w = 320, int h = 240) {
    const std::string path = dir_ + "/" + name;
    cv::Mat img = cv::imread(sample_), small;
    cv::resize(img, small, cv::Size(w, h));
    cv::VideoWriter out(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, small.size());
    EXPECT_TRUE(out.isOpened());
    for (int i = 0; i < frames; ++i) out.write(small);
    return path;
  }
  std::string ubd_, offline_, dir_, sample_, good_;
};

// Row: a PNG header claiming 1,000,000 x 1,000,000 pixels, to detect and classify.
TEST_F(HostileInput, HugePngHeaderIsRefusedByNameAndLaterInputsGoOn) {
  const std::string huge = dir_ + "/huge.png";
  spit(huge, png_header_only(1000000, 1000000));
  const std::string json = dir_ + "/huge.json";
  Result r = run(ubd_ + " detect --json " + json + " " + huge + " " + good_);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_one_line(r, "image is 1000000x1000000 pixels; ubd's limit is 8192 pixels per side and 16 Mpixel");
  const std::string text = slurp(json);
  EXPECT_TRUE(valid_json_array(text)) << text;
  EXPECT_EQ(count_of(text, "\"error\""), 1) << text;
  EXPECT_EQ(count_of(text, "\"width\": 472"), 1) << text;  // the later input was processed

  const std::string csv = dir_ + "/boxes.csv";
  spit(csv, "image,x,y,w,h\nhuge.png,10,10,100,100\ngood.jpg,259,191,127,127\n");
  const std::string cjson = dir_ + "/classify.json";
  r = run(ubd_ + " classify --boxes " + csv + " --json " + cjson);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_one_line(r, "ubd's limit is 8192 pixels per side");
  const std::string ctext = slurp(cjson);
  EXPECT_TRUE(valid_json_array(ctext)) << ctext;
  EXPECT_EQ(count_of(ctext, "\"error\""), 1) << ctext;
  EXPECT_EQ(count_of(ctext, "\"label\""), 1) << ctext;
}

// Row: a real, decodable image above the size limit is refused from its header, at once.
TEST_F(HostileInput, OversizedRealImageIsRefusedBeforeDecoding) {
  const std::string wide = dir_ + "/wide.png";
  ASSERT_TRUE(cv::imwrite(wide, cv::Mat(8, 9000, CV_8UC3, cv::Scalar(50, 90, 130))));
  const Result r = run(ubd_ + " detect --no-pose " + wide);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_one_line(r, "image is 9000x8 pixels; ubd's limit is 8192 pixels per side");
  EXPECT_LT(r.seconds, 10.0);
}

// Row: blob-to-c on a directory.
TEST_F(HostileInput, BlobToCOnADirectoryIsAnError) {
  const std::string out = dir_ + "/out.c";
  const Result r = run(ubd_ + " blob-to-c " + dir_ + " " + out + " model");
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "is not a regular file");
  EXPECT_FALSE(file_exists(out));
}

// Row: blob-to-c with "*/" in the path produces C that compiles.
TEST_F(HostileInput, BlobToCWithCommentCloserInThePathCompiles) {
  if (std::system("command -v cc > /dev/null 2>&1") != 0) GTEST_SKIP() << "no C compiler";
  const std::string odd = dir_ + "/a*";
  ASSERT_EQ(mkdir(odd.c_str(), 0755), 0);
  const std::string blob = odd + "/pose.ubm";
  spit(blob, slurp(ubd::test::data_path("../models/shipped/pose.ubm")));
  const std::string out = dir_ + "/pose_blob.c";
  const Result r = run(ubd_ + " blob-to-c \"" + blob + "\" " + out + " pose_blob");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(out).find("a* /pose.ubm"), std::string::npos);
  const Result cc = run("cc -std=c99 -Wall -Werror -c " + out + " -o " + dir_ + "/pose_blob.o");
  EXPECT_EQ(cc.status, 0) << cc.err;
}

// Row: a MAT file whose struct claims a huge dimension, to import-toolbox.
TEST_F(HostileInput, MatFileClaimingHugeDimensionsIsRefusedQuickly) {
  if (!file_exists(offline_)) GTEST_SKIP() << "ubd-offline not built";
  // The golden toolbox detector, inflated to a plain MAT v5 file, then its top struct's
  // dimensions patched (1 x 1 -> 1 x 2^31-1, 1 x 2e7) and its first field's (1 x 1 -> 1e5 x 1e5).
  const std::string mat = slurp(ubd::test::data_path("golden/AcfInriaDetector.mat"));
  ASSERT_GT(mat.size(), 136u);
  std::uint32_t n;
  std::memcpy(&n, mat.data() + 132, 4);
  std::vector<unsigned char> raw(4u << 20);
  uLongf raw_size = raw.size();
  ASSERT_EQ(uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(mat.data() + 136), n), Z_OK);
  const std::string plain = mat.substr(0, 128) + std::string(reinterpret_cast<char*>(raw.data()), raw_size);
  const std::string ok_path = dir_ + "/plain.mat";
  spit(ok_path, plain);
  Result r = run(offline_ + " import-toolbox " + ok_path + " " + dir_ + "/plain.ubm");
  ASSERT_EQ(r.status, 0) << r.err;  // the unpatched file imports
  const std::size_t top_dims = 128 + 8 + 16 + 8;
  const std::size_t first_field_dims = 128 + 8 + 16 + 16 + 16 + 8 + 24 + 8 + 16 + 8;
  struct Patch {
    std::size_t at;
    std::int32_t rows, cols;
  };
  for (const Patch p : {Patch{top_dims, 1, 2147483647}, Patch{top_dims, 1, 20000000},
                        Patch{first_field_dims, 100000, 100000}, Patch{first_field_dims, 1, 30000000}}) {
    std::string bad = plain;
    std::memcpy(&bad[p.at], &p.rows, 4);
    std::memcpy(&bad[p.at + 4], &p.cols, 4);
    const std::string path = dir_ + "/bad.mat", out = dir_ + "/bad.ubm";
    spit(path, bad);
    r = run(offline_ + " import-toolbox " + path + " " + out);
    EXPECT_EQ(r.status, 1) << p.rows << "x" << p.cols << ": " << r.err;
    expect_one_line(r, "malformed MAT file");
    EXPECT_LT(r.seconds, 10.0);
    EXPECT_FALSE(file_exists(out));
  }
}

// Row: detect with the address space limited: the arena that does not fit is reported with its
// size and the frame; the next input still runs; no hang.
TEST_F(HostileInput, ArenaThatDoesNotFitIsReportedWithItsSize) {
  const std::string big = dir_ + "/big.png";
  ASSERT_TRUE(cv::imwrite(big, cv::Mat(3000, 4000, CV_8UC3, cv::Scalar(90, 120, 150))));
  const std::string json = dir_ + "/mem.json";
  const Result r = run("ulimit -v 600000; exec " + ubd_ + " detect --no-pose --json " + json + " " + big + " " + good_);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_one_line(r, "MB for a 4000x3000 frame");
  EXPECT_NE(r.err.find("out of memory: the detector needs "), std::string::npos) << r.err;
  EXPECT_EQ(count_of(slurp(json), "\"width\": 472"), 1);
  // Tighter limits: the run ends (done, or a one-line error, or the dynamic loader failing before
  // main when the 244 libraries do not fit), never an abort or a hang.
  for (const char* kb : {"500000", "400000", "300000"}) {
    const Result t = run(std::string("ulimit -v ") + kb + "; exec " + ubd_ + " detect --json " + json + " " + good_);
    EXPECT_TRUE(t.status == 0 || t.status == 1 || t.status == 2 || t.status == 127)
        << kb << ": " << t.status << " " << t.err;
    EXPECT_LT(t.seconds, 60.0) << kb;
  }
}

// Row: --out DIR DIR/image.jpg (and a video): refused, the input intact.
TEST_F(HostileInput, OutNeverWritesOverAnInput) {
  const std::string before = slurp(good_);
  Result r = run(ubd_ + " detect --out " + dir_ + " " + good_);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "would write " + dir_ + "/good.jpg over the input");
  EXPECT_EQ(slurp(good_), before);
  const std::string clip = video("clip.avi", 3);
  const std::string clip_before = slurp(clip);
  r = run(ubd_ + " detect --out " + dir_ + " " + clip);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "over the input");
  EXPECT_EQ(slurp(clip), clip_before);
  // --json naming an input is refused too.
  r = run(ubd_ + " detect --json " + good_ + " " + good_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(slurp(good_), before);
  // So is --json naming an annotated copy's place, however spelled, before either exists (the JSON
  // renamed into place at the end would replace the copy).
  for (const std::string& json : {dir_ + "/new/good.jpg", dir_ + "/new/./good.jpg", dir_ + "/x/../new//good.jpg"}) {
    r = run(ubd_ + " detect --no-pose --json " + json + " --out " + dir_ + "/new " + good_);
    EXPECT_EQ(r.status, 2) << json << ": " << r.err;
    expect_one_line(r, "--out would write " + dir_ + "/new/good.jpg over the --json file");
    EXPECT_FALSE(file_exists(dir_ + "/new/good.jpg"));
  }
}

// Row: --out D a/x.jpg b/x.jpg: both annotated copies kept.
TEST_F(HostileInput, SameFileNameFromTwoFoldersKeepsBothOutputs) {
  std::system(("mkdir -p " + dir_ + "/a " + dir_ + "/b").c_str());
  spit(dir_ + "/a/x.jpg", slurp(good_));
  cv::Mat flipped;
  cv::flip(cv::imread(good_), flipped, 1);
  ASSERT_TRUE(cv::imwrite(dir_ + "/b/x.jpg", flipped));
  const std::string json = dir_ + "/two.json";
  const Result r = run(ubd_ + " detect --json " + json + " --out " + dir_ + "/D " + dir_ + "/a/x.jpg " + dir_ +
                       "/b/x.jpg");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(file_exists(dir_ + "/D/x.jpg"));
  EXPECT_TRUE(file_exists(dir_ + "/D/x-2.jpg"));
  EXPECT_NE(slurp(dir_ + "/D/x.jpg"), slurp(dir_ + "/D/x-2.jpg"));
  const std::string text = slurp(json);
  EXPECT_NE(text.find("\"annotated\": \"" + dir_ + "/D/x-2.jpg\""), std::string::npos) << text;
  expect_one_line(r, "its annotated copy is " + dir_ + "/D/x-2.jpg");
}

// Row: classify --json /dev/full, detect --json /dev/full, a failed annotated-image write.
TEST_F(HostileInput, FailedWritesGiveANonZeroExit) {
  if (!file_exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string csv = dir_ + "/boxes.csv";
  spit(csv, "image,x,y,w,h\ngood.jpg,259,191,127,127\n");
  Result r = run(ubd_ + " classify --boxes " + csv + " --json /dev/full");
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "cannot write /dev/full: No space left on device");
  r = run(ubd_ + " detect --json /dev/full " + good_);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "cannot write /dev/full");
  // The annotated copy's place is taken by a directory: that input fails, the run says so, and
  // the image keeps one record, its detections with the copy's error beside them.
  std::system(("mkdir -p " + dir_ + "/D/good.jpg").c_str());
  const std::string json = dir_ + "/copy.json";
  r = run(ubd_ + " detect --no-pose --out " + dir_ + "/D --json " + json + " " + good_);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_one_line(r, "cannot write the annotated copy");
  const std::string text = slurp(json);
  EXPECT_EQ(count_of(text, "\"image\""), 1) << text;
  EXPECT_EQ(count_of(text, "\"annotated_error\": \"cannot write the annotated copy"), 1) << text;
  EXPECT_EQ(count_of(text, "\"detections\": ["), 1) << text;
  EXPECT_EQ(count_of(text, "\"error\""), 0) << text;
  EXPECT_EQ(count_of(text, "\"annotated\""), 0) << text;
}

// Row: --pose-model naming a missing or a wrong blob.
TEST_F(HostileInput, UnusablePoseModelIsAnError) {
  const std::string json = dir_ + "/pose.json";
  Result r = run(ubd_ + " detect --pose-model " + dir_ + "/missing.ubm --json " + json + " " + good_);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "--pose-model: cannot open pose model");
  EXPECT_FALSE(file_exists(json));
  r = run(ubd_ + " detect --pose-model " + ubd::test::data_path("../models/shipped/acfinria.ubm") + " " + good_);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "--pose-model");
}

// Files in `dir` named like an output's temporary file whose text holds `what` `times` times or more.
bool temp_file_holds(const std::string& dir, const std::string& what, int times) {
  bool found = false;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d))
      if (std::strstr(e->d_name, ".ubd-") != nullptr && count_of(slurp(dir + "/" + e->d_name), what) >= times)
        found = true;
    closedir(d);
  }
  return found;
}

// Row: SIGINT / SIGTERM / SIGKILL during detect --json over a video. The video comes through a
// named pipe that holds only its first frames until the signal is sent, so the run cannot end
// before it however the processes are scheduled; inotify says when the records are written.
TEST_F(HostileInput, InterruptedRunLeavesValidJsonAndNeverEmptiesTheEarlierFile) {
  const std::string clip_bytes = slurp(video("long.avi", 40));
  // About a dozen 320x240 frames: enough for the demuxer to open the stream and for three records.
  const std::string first_frames = clip_bytes.substr(0, 300000);
  ASSERT_LT(first_frames.size(), clip_bytes.size());
  const std::string stream = dir_ + "/stream.avi";
  for (const int sig : {SIGTERM, SIGINT, SIGKILL}) {
    SCOPED_TRACE("signal " + std::to_string(sig));
    const std::string out = dir_ + "/run";
    std::system(("rm -rf " + out + " " + stream + " && mkdir -p " + out).c_str());
    const std::string json = out + "/frames.json";
    spit(json, "OLD");
    ASSERT_EQ(mkfifo(stream.c_str(), 0600), 0) << std::strerror(errno);
    // Read-write: the open does not wait for a reader, and the pipe stays open (no end of the
    // video) until this end is closed. The pipe is made large enough to take the frames at once.
    const int feed = open(stream.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    ASSERT_GE(feed, 0) << std::strerror(errno);
    fcntl(feed, F_SETPIPE_SZ, 1 << 20);
    ASSERT_EQ(write(feed, first_frames.data(), first_frames.size()), static_cast<ssize_t>(first_frames.size()))
        << "the pipe cannot hold the first frames: " << std::strerror(errno);
    const int watch = inotify_init1(IN_CLOEXEC);
    ASSERT_GE(watch, 0) << std::strerror(errno);
    ASSERT_GE(inotify_add_watch(watch, out.c_str(), IN_CREATE | IN_MODIFY | IN_CLOSE_WRITE | IN_MOVED_TO), 0);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      execl(ubd_.c_str(), "ubd", "detect", "--every-frame", "--json", json.c_str(), stream.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    // Until three records are in the temporary file: every write to it wakes the poll; a minute
    // without one is a run that is stuck.
    bool running = false, exited = false;
    while (!(running = temp_file_holds(out, "\"image\"", 3))) {
      int status = 0;
      if ((exited = waitpid(pid, &status, WNOHANG) == pid)) break;
      pollfd p{watch, POLLIN, 0};
      if (poll(&p, 1, 60000) <= 0) break;
      char events[4096];
      [[maybe_unused]] const ssize_t n = read(watch, events, sizeof events);
    }
    close(watch);
    if (!running) {
      close(feed);
      if (!exited) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
      }
    }
    ASSERT_TRUE(running) << (exited ? "the run ended before it wrote three records" : "the run never wrote records");
    EXPECT_EQ(slurp(json), "OLD") << "the earlier output was touched before the run ended";
    kill(pid, sig);
    close(feed);  // the end of the stream: a run still reading it after the signal stops there
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    if (sig == SIGKILL) {
      EXPECT_TRUE(WIFSIGNALED(status));
      EXPECT_EQ(slurp(json), "OLD");  // nothing can run on SIGKILL: the earlier file stays whole
      continue;
    }
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    const std::string text = slurp(json);
    EXPECT_TRUE(valid_json_array(text)) << text.substr(text.size() > 300 ? text.size() - 300 : 0);
    EXPECT_NE(text.find(sig == SIGINT ? "{\"interrupted\": \"SIGINT\"}" : "{\"interrupted\": \"SIGTERM\"}"),
              std::string::npos);
    EXPECT_GE(count_of(text, "\"detections\""), 3);
    EXPECT_EQ(temp_files(out), 0);
  }
}

// Starts `ubd args...` with stdout to `out_fd` (/dev/null when -1) and stderr to `err_path`; the
// child's pid.
pid_t start_ubd(const std::string& ubd, const std::vector<std::string>& args, const std::string& err_path,
                int out_fd = -1) {
  std::vector<char*> argv{const_cast<char*>("ubd")};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = out_fd >= 0 ? out_fd : open("/dev/null", O_WRONLY);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    execv(ubd.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Waits (60 s at most) until the process sleeps in the kernel at a place whose name contains one
// of `places` (/proc/PID/wchan: "pipe_write" blocked writing a full pipe, "wait_for_partner"
// opening a FIFO nobody reads). false when it exited or never got there.
bool wait_until_blocked_in(pid_t pid, const std::vector<std::string>& places) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    const std::string where = slurp("/proc/" + std::to_string(pid) + "/wchan");
    for (const std::string& p : places)
      if (where.find(p) != std::string::npos) return true;
    pollfd none{-1, 0, 0};
    poll(&none, 0, 2);  // a short wait between looks, not a guess at how long the run takes
  }
  return false;
}

// Waits (60 s at most) until no signal is pending for the process (/proc/PID/status SigPnd and
// ShdPnd zero): a signal it was sent has been taken, its handler has run.
bool wait_until_signal_taken(pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    std::istringstream status(slurp("/proc/" + std::to_string(pid) + "/status"));
    int pending_sets = 0, empty_sets = 0;
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("SigPnd:", 0) != 0 && line.rfind("ShdPnd:", 0) != 0) continue;
      ++pending_sets;
      if (line.find_first_not_of("0\t ", 7) == std::string::npos) ++empty_sets;
    }
    if (pending_sets == 2 && empty_sets == 2) return true;
    pollfd none{-1, 0, 0};
    poll(&none, 0, 2);
  }
  return false;
}

// Where a process sleeps while opening a FIFO that has nobody at its other end (kernels name it
// differently).
const std::vector<std::string> kWaitingForFifoPartner{"wait_for_partner", "fifo_open", "pipe_wait"};

// How a run interrupted by interrupt_when_blocked() ended.
struct Interrupted {
  bool ok = false;       // it blocked, took the signal and exited
  int exit_status = -1;  // when ok
  std::string problem;   // when not
};

// Starts `ubd args...` (stderr to `err_path`), waits until it blocks in one of `places`, sends it
// `sig` and waits for it to end.
Interrupted interrupt_when_blocked(const std::string& ubd, const std::vector<std::string>& args,
                                   const std::string& err_path, const std::vector<std::string>& places, int sig) {
  Interrupted r;
  const pid_t pid = start_ubd(ubd, args, err_path);
  if (pid <= 0) {
    r.problem = std::string("fork failed: ") + std::strerror(errno);
    return r;
  }
  if (!wait_until_blocked_in(pid, places)) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    r.problem = "the command never blocked where expected: " + slurp(err_path);
    return r;
  }
  kill(pid, sig);
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) {
    r.problem = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) : "no exit status";
    return r;
  }
  r.ok = true;
  r.exit_status = WEXITSTATUS(status);
  return r;
}

// Everything the pipe's writers send until they all close it (60 s without data is a hang).
std::string read_until_eof(int fd) {
  std::string text;
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 60000) <= 0) return text + "<no data for 60 s>";
    char buf[65536];
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n == 0) return text;
    if (n < 0 && errno != EAGAIN && errno != EINTR) return text + "<read error>";
    if (n > 0) text.append(buf, static_cast<std::size_t>(n));
  }
}

// Row: SIGTERM / SIGINT while `detect --json FIFO` is blocked writing to a reader that has stopped
// reading: once the reader reads again, it gets a whole JSON document ending with the
// interruption record; the write is not lost and no write error is reported.
TEST_F(HostileInput, SignalWhileTheJsonPipeIsFullStillEndsTheDocument) {
  // 200 records of about 1.4 KB: far more than the 4 KB pipe the reader leaves unread.
  const std::string clip = video("pipe.avi", 200);
  const std::string fifo = dir_ + "/frames.json";
  for (const int sig : {SIGTERM, SIGINT}) {
    SCOPED_TRACE("signal " + std::to_string(sig));
    unlink(fifo.c_str());
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    // The read end first (non-blocking: it needs no writer), so the command's open does not wait.
    const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    ASSERT_GE(reader, 0) << std::strerror(errno);
    fcntl(reader, F_SETPIPE_SZ, 4096);
    const std::string err = dir_ + "/pipe_err.txt";
    const pid_t pid = start_ubd(ubd_, {"detect", "--no-pose", "--every-frame", "--json", fifo, clip}, err);
    ASSERT_GT(pid, 0);
    const bool blocked = wait_until_blocked_in(pid, {"pipe_write"});
    if (!blocked) kill(pid, SIGKILL);
    ASSERT_TRUE(blocked) << "the command never blocked writing the full pipe: " << slurp(err);
    kill(pid, sig);
    // The reader reads only once the signal has been taken, so the blocked write sees it.
    EXPECT_TRUE(wait_until_signal_taken(pid));
    const std::string text = read_until_eof(reader);
    close(reader);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    EXPECT_TRUE(valid_json_array(text)) << text.substr(text.size() > 300 ? text.size() - 300 : 0);
    EXPECT_NE(text.find(sig == SIGINT ? "{\"interrupted\": \"SIGINT\"}" : "{\"interrupted\": \"SIGTERM\"}"),
              std::string::npos)
        << text.substr(text.size() > 300 ? text.size() - 300 : 0);
    EXPECT_GE(count_of(text, "\"detections\""), 2);
    const std::string said = slurp(err);
    EXPECT_EQ(said.find("cannot write"), std::string::npos) << said;
    EXPECT_EQ(count_of(said, "interrupted (signal " + std::to_string(sig) + ")"), 1) << said;
  }
}

// Row: a signal while `detect --json FIFO` waits for the FIFO's reader: one line, 128 + N.
TEST_F(HostileInput, SignalWhileWaitingForTheJsonReaderIsAnInterruption) {
  const std::string fifo = dir_ + "/nobody.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  const std::string err = dir_ + "/open_err.txt";
  const Interrupted ended = interrupt_when_blocked(ubd_, {"detect", "--no-pose", "--json", fifo, good_}, err,
                                                   kWaitingForFifoPartner, SIGTERM);
  ASSERT_TRUE(ended.ok) << ended.problem;
  EXPECT_EQ(ended.exit_status, 128 + SIGTERM);
  const std::string said = slurp(err);
  EXPECT_EQ(count_of(said, "\n"), 1) << said;
  EXPECT_EQ(count_of(said, "interrupted (signal 15) while waiting for a reader of " + fifo), 1) << said;
}

// Row: SIGTERM / SIGINT while `classify` waits for a box CSV that is a named pipe nobody writes:
// one line, 128 + N, and no JSON (an earlier file of that name is left as it was, and no
// temporary file stays behind).
TEST_F(HostileInput, SignalWhileClassifyWaitsForItsCsvWritesNothing) {
  const std::string fifo = dir_ + "/boxes.csv", json = dir_ + "/pose.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  for (const int sig : {SIGTERM, SIGINT}) {
    SCOPED_TRACE("signal " + std::to_string(sig));
    spit(json, "earlier\n");
    const std::string err = dir_ + "/classify_err.txt";
    const Interrupted ended = interrupt_when_blocked(ubd_, {"classify", "--boxes", fifo, "--json", json}, err,
                                                     kWaitingForFifoPartner, sig);
    ASSERT_TRUE(ended.ok) << ended.problem;
    EXPECT_EQ(ended.exit_status, 128 + sig);
    const std::string said = slurp(err);
    EXPECT_EQ(count_of(said, "\n"), 1) << said;
    EXPECT_EQ(count_of(said, "ubd classify: interrupted (signal " + std::to_string(sig) + ") after 0 of 0 rows"), 1)
        << said;
    EXPECT_EQ(slurp(json), "earlier\n");
    const Result listing = run("ls -A " + dir_ + " >&2");
    EXPECT_EQ(listing.err.find(".ubd-"), std::string::npos) << listing.err;  // OutputFile's temporary names
  }
}

// Row: --out naming a folder that refuses new files (/proc/1 refuses them even to root, where a
// read-only folder would not): one line before anything runs, rc 2, no JSON, instead of an
// error for every input.
TEST_F(HostileInput, OutFolderThatRefusesFilesIsRefusedOnceUpFront) {
  const std::string json = dir_ + "/refused.json";
  const Result r = run(ubd_ + " detect --no-pose --json " + json + " --out /proc/1 " + good_ + " " + good_);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "ubd detect: cannot create files in /proc/1: ");
  EXPECT_EQ(count_of(r.err, "\n"), 1) << r.err;
  EXPECT_FALSE(file_exists(json));
}

// Row: --out DIR where DIR/good.jpg is a named pipe gets the encoded annotated image; a video's
// place being a pipe, or DIR itself not a directory, is refused before anything runs (no wait).
TEST_F(HostileInput, AnnotatedImageGoesIntoANamedPipeAndAVideoIsRefusedOne) {
  const std::string out = dir_ + "/D";
  ASSERT_EQ(mkdir(out.c_str(), 0755), 0);
  const std::string image_fifo = out + "/good.jpg";
  ASSERT_EQ(mkfifo(image_fifo.c_str(), 0600), 0) << std::strerror(errno);
  const int reader = open(image_fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  ASSERT_GE(reader, 0) << std::strerror(errno);
  const std::string json = dir_ + "/fifo_out.json", err = dir_ + "/fifo_err.txt";
  const pid_t pid = start_ubd(ubd_, {"detect", "--no-pose", "--json", json, "--out", out, good_}, err);
  ASSERT_GT(pid, 0);
  const std::string bytes = read_until_eof(reader);
  close(reader);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(err);
  const cv::Mat annotated = cv::imdecode(std::vector<unsigned char>(bytes.begin(), bytes.end()), cv::IMREAD_COLOR);
  const cv::Mat input = cv::imread(good_);
  ASSERT_FALSE(annotated.empty()) << bytes.size() << " bytes that do not decode";
  EXPECT_EQ(annotated.size(), input.size());
  EXPECT_NE(slurp(json).find("\"annotated\": \"" + image_fifo + "\""), std::string::npos) << slurp(json);
  EXPECT_EQ(temp_files(out), 0);

  const std::string clip = video("clip.avi", 3);
  const std::string video_fifo = out + "/clip.avi";
  ASSERT_EQ(mkfifo(video_fifo.c_str(), 0600), 0) << std::strerror(errno);
  Result r = run(ubd_ + " detect --no-pose --out " + out + " " + clip);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "the annotated video " + video_fifo + " would go to a named pipe; a video needs a regular file");
  EXPECT_LT(r.seconds, 30.0);

  r = run(ubd_ + " detect --no-pose --out " + image_fifo + " " + good_);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, image_fifo + " is not a directory");
  r = run(ubd_ + " detect --no-pose --json " + good_ + "/x.json " + clip);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, good_ + " is not a directory");
}

// Row: the file-size limit (`ulimit -f`) reached by the JSON or by an annotated video: reported
// like a full disk (SIGXFSZ would kill the run and leave temporary files); a video the encoder
// could not finish is not renamed into place.
TEST_F(HostileInput, FileSizeLimitIsAWriteErrorAndLeavesNoPartialOutput) {
  const std::string clip = video("clip.avi", 3);  // its annotated copy is about 90 KB
  const std::string out = dir_ + "/E", json = dir_ + "/limited.json";
  Result r = run("ulimit -f 40; exec " + ubd_ + " detect --no-pose --every-frame --json " + json + " --out " + out +
                 " " + clip);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_one_line(r, "cannot write the annotated video " + out + "/clip.avi: the encoder's writes were cut short");
  EXPECT_FALSE(file_exists(out + "/clip.avi"));
  EXPECT_EQ(temp_files(out), 0);
  const std::string text = slurp(json);
  EXPECT_TRUE(valid_json_array(text)) << text;
  EXPECT_EQ(count_of(text, "\"error\": \"cannot write the annotated video"), 1) << text;

  r = run("ulimit -f 1; exec " + ubd_ + " detect --no-pose --every-frame --json " + json + " " + clip);
  EXPECT_EQ(r.status, 2) << r.err;
  expect_one_line(r, "cannot write " + json + ": File too large");
  EXPECT_EQ(temp_files(dir_), 0);
}

// Row: the JSON pipe's reader goes away while the command is blocked writing to it: one line
// "Broken pipe", rc 2 (SIGPIPE would kill the run), the unfinished annotated video removed; the
// same for printed detections into a pipe whose reader is gone.
TEST_F(HostileInput, ReaderLeavingTheJsonPipeIsAWriteError) {
  const std::string clip = video("pipe.avi", 200);
  const std::string fifo = dir_ + "/frames.json", out = dir_ + "/V", err = dir_ + "/epipe_err.txt";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  ASSERT_GE(reader, 0) << std::strerror(errno);
  fcntl(reader, F_SETPIPE_SZ, 4096);
  const pid_t pid = start_ubd(ubd_, {"detect", "--no-pose", "--every-frame", "--json", fifo, "--out", out, clip}, err);
  ASSERT_GT(pid, 0);
  const bool blocked = wait_until_blocked_in(pid, {"pipe_write"});
  if (!blocked) kill(pid, SIGKILL);
  close(reader);
  ASSERT_TRUE(blocked) << "the command never blocked writing the full pipe: " << slurp(err);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string said = slurp(err);
  EXPECT_EQ(count_of(said, "cannot write " + fifo + ": Broken pipe"), 1) << said;
  EXPECT_FALSE(file_exists(out + "/pipe.avi"));
  EXPECT_EQ(temp_files(out), 0);

  // Printed detections into a pipe nobody reads (`ubd detect ... | head` once head is gone).
  int ends[2];
  ASSERT_EQ(pipe(ends), 0);
  close(ends[0]);
  const pid_t printer = start_ubd(ubd_, {"detect", "--no-pose", good_, good_}, err, ends[1]);
  close(ends[1]);
  ASSERT_GT(printer, 0);
  ASSERT_EQ(waitpid(printer, &status, 0), printer);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(slurp(err), "ubd detect: cannot write to stdout: Broken pipe\n");
}

// Row: a truncated video is reported.
TEST_F(HostileInput, TruncatedVideoIsReported) {
  const std::string clip = video("whole.avi", 40);
  const std::string bytes = slurp(clip);
  const std::string cut = dir_ + "/cut.avi";
  spit(cut, bytes.substr(0, bytes.size() * 6 / 10));
  const std::string json = dir_ + "/cut.json";
  Result r = run(ubd_ + " detect --no-pose --json " + json + " " + clip);
  EXPECT_EQ(r.status, 0) << r.err;  // the whole one is fine
  r = run(ubd_ + " detect --no-pose --json " + json + " " + cut);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_one_line(r, "of its 40 frames (truncated or damaged)");
  const std::string text = slurp(json);
  EXPECT_TRUE(valid_json_array(text));
  EXPECT_NE(text.find("truncated or damaged"), std::string::npos);
}

// Decoders' own messages (libjpeg, libpng) come folded into ubd's one line; printed results that
// stdout cannot take fail the run.
TEST_F(HostileInput, DecoderMessagesAreFoldedIntoOneLine) {
  const std::string jpeg = slurp(good_);
  spit(dir_ + "/cut.jpg", jpeg.substr(0, 3000));
  ASSERT_TRUE(cv::imwrite(dir_ + "/p.png", cv::Mat(40, 40, CV_8UC3, cv::Scalar(1, 2, 3))));
  const std::string png = slurp(dir_ + "/p.png");
  spit(dir_ + "/cut.png", png.substr(0, 60));
  const std::string json = dir_ + "/cut.json";
  Result r = run(ubd_ + " detect --no-pose --json " + json + " " + dir_ + "/cut.jpg " + dir_ + "/cut.png");
  EXPECT_EQ(r.status, 1) << r.err;
  expect_one_line(r, "cut.jpg: the decoder says: Premature end of JPEG file");
  expect_one_line(r, "cannot decode image " + dir_ + "/cut.png");
  EXPECT_EQ(count_of(r.err, "\n"), 2) << r.err;
  if (file_exists("/dev/full")) {
    r = run(ubd_ + " detect --no-pose " + good_ + " > /dev/full");
    EXPECT_EQ(r.status, 2) << r.err;
    expect_one_line(r, "cannot write to stdout");
  }
}

// Row: --json naming the descriptor of a stdout redirected to a file (/proc/self/fd/1, a link to
// it, /dev/fd/1; /dev/stdout is the same, not run here: a failure as root would replace it).
TEST_F(HostileInput, JsonToAStdoutRedirectedToAFileReachesTheFile) {
  const std::string link = dir_ + "/my_stdout";
  ASSERT_EQ(symlink("/proc/self/fd/1", link.c_str()), 0) << std::strerror(errno);
  for (const std::string& json : {std::string("/proc/self/fd/1"), link, std::string("/dev/fd/1")}) {
    SCOPED_TRACE(json);
    const std::string out = dir_ + "/stdout.json";
    spit(out, "[]\n");  // appended to, as `>>` asks
    const Result r = run(ubd_ + " detect --no-pose --json " + json + " " + good_ + " >> " + out);
    EXPECT_EQ(r.status, 0) << r.err;
    const std::string text = slurp(out);
    ASSERT_GT(text.size(), 3u);
    EXPECT_EQ(text.substr(0, 3), "[]\n");
    EXPECT_TRUE(valid_json_array(text.substr(3))) << text;
    EXPECT_EQ(count_of(text, "\"width\": 472"), 1) << text;
    EXPECT_EQ(temp_files(dir_), 0);
  }
  struct stat st {};
  ASSERT_EQ(lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link was replaced by a file";
}

// Row: `--json -` is standard output, piped or redirected; no file named "-" appears.
TEST_F(HostileInput, JsonDashIsStandardOutput) {
  const std::string out = dir_ + "/dash.json";
  Result r = run("cd " + dir_ + " && " + ubd_ + " detect --no-pose --json - " + good_ + " > " + out);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(valid_json_array(slurp(out))) << slurp(out);
  EXPECT_EQ(count_of(slurp(out), "\"width\": 472"), 1);
  r = run("cd " + dir_ + " && " + ubd_ + " detect --no-pose --json - " + good_ + " | cat > " + out);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(valid_json_array(slurp(out))) << slurp(out);
  EXPECT_FALSE(file_exists(dir_ + "/-"));
  EXPECT_EQ(temp_files(dir_), 0);
}

// Outputs replace an earlier file only when complete; nothing temporary is left behind.
TEST_F(HostileInput, SuccessfulRunReplacesTheEarlierOutputAndLeavesNoTemporaryFile) {
  const std::string json = dir_ + "/o/result.json";
  std::system(("mkdir -p " + dir_ + "/o").c_str());
  spit(json, "OLD");
  const Result r = run(ubd_ + " detect --json " + json + " --out " + dir_ + "/o " + good_);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(valid_json_array(slurp(json)));
  EXPECT_TRUE(file_exists(dir_ + "/o/good.jpg"));
  EXPECT_EQ(temp_files(dir_ + "/o"), 0);
}

}  // namespace
