#include "binpick/trial/progress.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <unistd.h>

namespace binpick::trial {
namespace {

constexpr int kBarWidth = 20;

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string two_digits(long long v) { return (v < 10 ? "0" : "") + std::to_string(v); }

}  // namespace

Progress::Progress(int total, std::string label, std::FILE* out, int terminal, bool quiet)
    : total_(std::max(total, 0)),
      label_(std::move(label)),
      out_(out),
      quiet_(quiet || out == nullptr),
      start_(std::chrono::steady_clock::now()),
      last_write_(start_) {
  if (out_ != nullptr) terminal_ = terminal < 0 ? isatty(fileno(out_)) != 0 : terminal != 0;
}

std::string Progress::format_duration(double seconds) {
  if (!std::isfinite(seconds)) return "--";
  const long long s = std::llround(std::max(seconds, 0.0));
  if (s < 60) return std::to_string(s) + "s";
  if (s < 3600) return std::to_string(s / 60) + "m" + two_digits(s % 60) + "s";
  return std::to_string(s / 3600) + "h" + two_digits((s % 3600) / 60) + "m";
}

void Progress::advance(int done, const std::string& note) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += std::max(done, 0);
  note_ = note;
  write_locked(false);
}

void Progress::add_total(int more) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ = std::max(done_, total_ + more);
}

std::string Progress::line() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return line_locked();
}

std::string Progress::line_locked() const {
  const double fraction = total_ > 0 ? std::min(1.0, static_cast<double>(done_) / total_) : 0.0;
  const int percent = static_cast<int>(std::floor(100.0 * fraction));
  const double elapsed = seconds_between(start_, std::chrono::steady_clock::now());
  std::string eta = "--";
  if (done_ > 0) eta = format_duration(elapsed / done_ * std::max(total_ - done_, 0));

  const int filled = static_cast<int>(std::floor(kBarWidth * fraction));
  std::string bar(static_cast<std::size_t>(filled), '=');
  if (filled < kBarWidth) {
    bar += '>';
    bar += std::string(static_cast<std::size_t>(kBarWidth - filled - 1), ' ');
  }
  std::string pct = std::to_string(percent) + "%";
  pct.insert(0, 4 - std::min<std::size_t>(pct.size(), 4), ' ');

  std::string s = label_ + " [" + bar + "] " + std::to_string(done_) + "/" + std::to_string(total_) + " " + pct +
                  "  ETA " + eta;
  if (!note_.empty()) s += "  " + note_;
  return s;
}

void Progress::write_locked(bool force) {
  if (quiet_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (terminal_) {
    // Carriage return, the line, then erase what a longer previous line left.
    std::fputs(("\r" + line_locked() + "\033[K").c_str(), out_);
    std::fflush(out_);
    last_write_ = now;
    return;
  }
  const int decile = total_ > 0 ? std::min(10, static_cast<int>(10LL * done_ / total_)) : 0;
  const bool new_step = decile > last_decile_;
  const bool interval_passed = seconds_between(last_write_, now) >= line_interval_s;
  if (!force && !new_step && !interval_passed) return;
  last_decile_ = std::max(last_decile_, decile);
  last_write_ = now;

  const int percent = total_ > 0 ? static_cast<int>(std::min<long long>(100, 100LL * done_ / total_)) : 0;
  const double elapsed = seconds_between(start_, now);
  std::string s = label_ + ": " + std::to_string(done_) + "/" + std::to_string(total_) + " (" +
                  std::to_string(percent) + "%), elapsed " + format_duration(elapsed) + ", ETA " +
                  (done_ > 0 ? format_duration(elapsed / done_ * std::max(total_ - done_, 0)) : std::string("--"));
  if (!note_.empty()) s += ", " + note_;
  s += '\n';
  std::fputs(s.c_str(), out_);
  std::fflush(out_);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_ || finished_) {
    finished_ = true;
    return;
  }
  finished_ = true;
  const double elapsed = seconds_between(start_, std::chrono::steady_clock::now());
  const std::string counts = std::to_string(done_) + "/" + std::to_string(total_);
  std::string s;
  if (terminal_) {
    const double fraction = total_ > 0 ? std::min(1.0, static_cast<double>(done_) / total_) : 1.0;
    const int filled = static_cast<int>(std::floor(kBarWidth * fraction));
    s = "\r" + label_ + " [" + std::string(static_cast<std::size_t>(filled), '=') +
        std::string(static_cast<std::size_t>(kBarWidth - filled), ' ') + "] " + counts + "  done in " +
        format_duration(elapsed) + "\033[K\n";
  } else {
    s = label_ + ": " + counts + ", done in " + format_duration(elapsed) + "\n";
  }
  std::fputs(s.c_str(), out_);
  std::fflush(out_);
}

}  // namespace binpick::trial
