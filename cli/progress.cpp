#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace fragcheck::cli {

namespace {

bool stderr_is_terminal() {
  const char* term = std::getenv("TERM");
  return ::isatty(STDERR_FILENO) == 1 && !(term && std::strcmp(term, "dumb") == 0);
}

}  // namespace

Progress::Progress(std::string what, size_t total, size_t min_total)
    : Progress(std::move(what), total, min_total, stderr, stderr_is_terminal()) {}

Progress::Progress(std::string what, size_t total, size_t min_total, std::FILE* out, bool terminal,
                   double interval_ms)
    : what_(std::move(what)),
      out_(out),
      total_(total),
      enabled_(total >= min_total),
      terminal_(terminal),
      interval_ms_(interval_ms >= 0 ? interval_ms : terminal ? 100 : 10000),
      // A terminal line appears at once; a plain line only once a run has taken an interval.
      last_ms_(terminal ? -1e9 : 0) {}

Progress::~Progress() { clear(); }

void Progress::step(const std::string& name) {
  ++done_;
  if (!enabled_) return;
  if (terminal_ && done_ >= total_) {
    clear();  // done: whatever the caller prints next starts on a clean line
    return;
  }
  const double now = clock_.ms();
  if (now - last_ms_ < interval_ms_) return;
  last_ms_ = now;
  draw(name);
}

void Progress::draw(const std::string& name) {
  const int percent = total_ ? int(100 * done_ / total_) : 100;
  if (terminal_) {
    // Keep the line short enough not to wrap on a narrow terminal: the name's tail only.
    std::string shown = name.size() > 50 ? "..." + name.substr(name.size() - 47) : name;
    std::fprintf(out_, "\r[%*zu/%zu] %3d%%  %s\x1b[K", int(std::to_string(total_).size()), done_, total_, percent,
                 shown.c_str());
    drawn_ = true;
  } else {
    std::fprintf(out_, "progress: %zu/%zu %s (%d%%), %.0f s\n", done_, total_, what_.c_str(), percent,
                 clock_.ms() / 1000.0);
  }
  std::fflush(out_);
}

void Progress::clear() {
  if (drawn_) {
    std::fputs("\r\x1b[K", out_);
    std::fflush(out_);
    drawn_ = false;
  }
}

}  // namespace fragcheck::cli
