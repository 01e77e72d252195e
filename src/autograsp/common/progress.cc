#include "autograsp/common/progress.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

namespace autograsp {
namespace {

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Clock(double s) {
  const long t = std::lround(std::max(0.0, s));
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

}  // namespace

ProgressReporter::ProgressReporter(std::string unit, int total, const Options& options,
                                   std::FILE* out, std::function<double()> clock)
    : unit_(std::move(unit)),
      total_(std::max(1, total)),
      options_(options),
      out_(out),
      clock_(clock ? std::move(clock) : std::function<double()>(SteadySeconds)) {
  options_.log_every_percent = std::clamp(options_.log_every_percent, 1, 100);
  options_.min_interval_s = std::max(0.0, options_.min_interval_s);
  start_s_ = clock_();
}

std::string ProgressReporter::Format(int done, int total, double elapsed_s, const std::string& unit,
                                     const std::string& detail) {
  total = std::max(1, total);
  done = std::clamp(done, 0, total);
  const int width = static_cast<int>(std::to_string(total).size());
  char head[96];
  std::snprintf(head, sizeof head, "[%*d/%d] %3d%%", width, done, total, 100 * done / total);
  std::string line = head;
  if (done > 0 && elapsed_s > 0) {
    const double rate = done / elapsed_s;
    char r[64];
    std::snprintf(r, sizeof r, " | %.*f %s/s", rate < 10 ? 2 : 1, rate, unit.c_str());
    line += r;
    line += " | ETA " + Clock((total - done) / rate);
  } else {
    line += " | -- " + unit + "/s | ETA --";
  }
  if (!detail.empty()) line += " | " + detail;
  return line;
}

void ProgressReporter::Draw(int done, const std::string& detail) {
  const std::string line = Format(done, total_, clock_() - start_s_, unit_, detail);
  if (options_.terminal) {
    // Clear to the end of the line: a shorter line must not leave the old tail.
    std::fprintf(out_, "\r%s\033[K", line.c_str());
    line_open_ = true;
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

void ProgressReporter::Update(int done, const std::string& detail) {
  if (finished_) return;
  done_ = std::clamp(done, 0, total_);
  detail_ = detail;
  const double now = clock_();
  if (options_.terminal) {
    if (done_ < total_ && now - last_draw_s_ < options_.min_interval_s) return;
    last_draw_s_ = now;
    Draw(done_, detail_);
    return;
  }
  // Plain: a line each time another log_every_percent is done, and at the end.
  const int logged = done_ * 100 / total_ / options_.log_every_percent;
  if (logged > last_logged_step_ || (done_ == total_ && !final_logged_)) {
    last_logged_step_ = logged;
    final_logged_ = done_ == total_;
    Draw(done_, detail_);
  }
}

void ProgressReporter::Note(const std::string& line) {
  if (finished_) {
    std::fprintf(out_, "%s\n", line.c_str());
    return;
  }
  if (options_.terminal && line_open_) std::fprintf(out_, "\r\033[K");
  std::fprintf(out_, "%s\n", line.c_str());
  if (options_.terminal && line_open_) Draw(done_, detail_);
  std::fflush(out_);
}

void ProgressReporter::Finish() {
  if (finished_) return;
  finished_ = true;
  if (options_.terminal && line_open_) {
    Draw(done_, detail_);
    std::fprintf(out_, "\n");
    std::fflush(out_);
  }
}

}  // namespace autograsp
