// Progress of a long run: a bar with an ETA on a terminal, plain lines
// otherwise (CI logs). Thread-safe.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace binpick::trial {

class Progress {
 public:
  /// `total` units of work (e.g. attempts expected); `out` is where it
  /// writes (stderr by default); `terminal` chooses the bar over plain lines
  /// (default: whether `out` is a terminal). `quiet` writes nothing.
  Progress(int total, std::string label, std::FILE* out = stderr, int terminal = -1, bool quiet = false);
  /// `done` more units finished; `note` is shown beside the bar (e.g. the
  /// experiment and the last outcome). Plain mode writes a line at most every
  /// `line_interval_s` seconds and at every 10% step.
  void advance(int done, const std::string& note);
  /// The total may grow or shrink (a run needs more or fewer attempts than
  /// expected); it never drops below what is done.
  void add_total(int more);
  /// Final line with the elapsed time (once; later calls write nothing).
  void finish();
  /// "1m05s", "12s", "2h03m".
  static std::string format_duration(double seconds);
  /// The bar line (for tests): "label [=====>    ] 12/40  30%  ETA 1m05s  note".
  std::string line() const;

  double line_interval_s = 10.0;

 private:
  void write_locked(bool force);
  mutable std::mutex mutex_;
  int total_ = 0;
  int done_ = 0;
  std::string label_;
  std::string note_;
  std::FILE* out_;
  bool terminal_ = false;
  bool quiet_ = false;
  int last_decile_ = 0;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_write_;
  std::string line_locked() const;
};

}  // namespace binpick::trial
