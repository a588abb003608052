#include "engine/cli/progress.h"

#include <cstdio>
#include <unistd.h>

#include "platform/clock.h"

namespace ubd {
namespace {
constexpr std::int64_t kRedrawNs = 100'000'000;        // terminal: redraw at most 10x a second
constexpr std::int64_t kLogRedrawNs = 10'000'000'000;  // log file: one line every 10 s
constexpr int kBarWidth = 30;

std::string format_seconds(double s) {
  char buf[32];
  if (s < 0 || s > 1e7) return "--:--";
  const int t = static_cast<int>(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%02d:%02d", t / 60, t % 60);
  return buf;
}
}  // namespace

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total), start_ns_(monotonic_ns()), is_tty_(isatty(2) != 0) {
  draw(0, false);
}

Progress::~Progress() {
  if (!finished_) done();
}

void Progress::tick(std::size_t n) {
  const std::size_t count = count_.fetch_add(n) + n;
  const std::int64_t now = monotonic_ns();
  if (now - last_draw_ns_ < (is_tty_ ? kRedrawNs : kLogRedrawNs)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (now - last_draw_ns_ < (is_tty_ ? kRedrawNs : kLogRedrawNs)) return;
  last_draw_ns_ = now;
  draw(count, false);
}

void Progress::done() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw(count_.load(), true);
}

void Progress::draw(std::size_t count, bool final_line) {
  const double elapsed = static_cast<double>(monotonic_ns() - start_ns_) * 1e-9;
  const double fraction = total_ > 0 ? static_cast<double>(count) / static_cast<double>(total_) : 0.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : -1.0;
  const int filled = static_cast<int>(fraction * kBarWidth + 0.5);
  std::string bar(static_cast<std::size_t>(filled > kBarWidth ? kBarWidth : filled), '#');
  bar.resize(kBarWidth, '.');
  std::fprintf(stderr, "%s%s [%s] %zu/%zu  %s elapsed, ETA %s%s", is_tty_ ? "\r" : "", label_.c_str(), bar.c_str(),
               count, total_, format_seconds(elapsed).c_str(), final_line ? "00:00" : format_seconds(eta).c_str(),
               (final_line || !is_tty_) ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace ubd
