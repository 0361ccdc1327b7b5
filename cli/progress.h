// Progress of a long run (`fragcheck test` over many files, `compare --sweep`) on stderr. On a
// terminal it is one line redrawn in place ("[ 120/412]  29%  name"), at most ten times a
// second, and erased at the end; when stderr is not a terminal (CI logs, pipes) it is a plain
// line every ten seconds, so a log shows that a long run is alive without being flooded.
// Results go to stdout as before.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

#include "base/stopwatch.h"

namespace fragcheck::cli {

class Progress {
 public:
  /// `what` names the unit counted ("files", "tessellations"); nothing is shown for runs of
  /// fewer than `min_total` units.
  Progress(std::string what, size_t total, size_t min_total = 2);
  /// The same on `out`, treated as a terminal or not as `terminal` says, redrawn at most every
  /// `interval_ms` (default: 100 ms on a terminal, 10 s elsewhere, the first plain line only
  /// after 10 s so that short runs print none). For tests.
  Progress(std::string what, size_t total, size_t min_total, std::FILE* out, bool terminal, double interval_ms = -1);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// One more unit done; `name` is what was just done. After the last unit the terminal line
  /// is erased.
  void step(const std::string& name);
  /// Erases the terminal line until the next step (call before printing to the terminal while
  /// a run is in progress; the destructor calls it too).
  void clear();

 private:
  void draw(const std::string& name);

  std::string what_;
  std::FILE* out_;
  size_t total_, done_ = 0;
  bool enabled_, terminal_, drawn_ = false;
  Stopwatch clock_;
  double interval_ms_;
  double last_ms_;
};

}  // namespace fragcheck::cli
