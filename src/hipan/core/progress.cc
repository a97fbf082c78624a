#include "hipan/core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>

namespace hipan {

static std::atomic<bool> g_quiet{false};

void Progress::set_quiet(bool quiet) { g_quiet = quiet; }

std::string format_duration(double s) {
  if (s < 60.0) return fmt::format("{:.1f}s", s);
  const int64_t t = static_cast<int64_t>(s + 0.5);
  if (t < 3600) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
}

std::string wall_cap_note(double used_s, double max_hours) {
  if (!std::isfinite(max_hours) || max_hours <= 0 || max_hours >= 1e6) return "";  // 1e9: the default, no cap
  return ", wall cap in " + format_duration(std::max(0.0, 3600.0 * max_hours - used_s));
}

std::string format_progress(const std::string& label, int64_t done, int64_t total, int64_t skipped,
                            const std::string& unit, double elapsed_s, bool final_line) {
  const double rate = elapsed_s > 0 ? static_cast<double>(done - skipped) / elapsed_s : 0.0;
  std::string eta = "--";
  if (rate > 0 && total > 0) eta = format_duration(static_cast<double>(std::max<int64_t>(total - done, 0)) / rate);
  return fmt::format("{}: {}/{} {} | {:.1f} {}/s | {} {}", label, done, total, unit, rate, unit,
                     final_line ? "took" : "eta", final_line ? format_duration(elapsed_s) : eta);
}

Progress::Progress(std::string label, int64_t total, std::string unit, bool quiet)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total),
      tty_(isatty(fileno(stderr)) != 0), quiet_(quiet),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

Progress::~Progress() {
  if (!finished_) finish();
}

void Progress::advance(int64_t n, const std::string& extra) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since >= (tty_ ? 0.2 : 5.0)) {
    last_draw_ = now;
    draw(false, extra);
  }
}

void Progress::skip(int64_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  skipped_ += n;
}

void Progress::finish(const std::string& extra) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw(true, extra);
}

void Progress::draw(bool final_line, const std::string& extra) {
  if (g_quiet || quiet_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = format_progress(label_, done_, total_, skipped_, unit_, elapsed, final_line);
  if (!extra.empty()) line += " | " + extra;
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), final_line ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace hipan
