#include "drivers/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace fiberdem {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

Progress::Progress(bool quiet, double interval)
    : quiet_(quiet),
      tty_(isatty(fileno(stderr)) != 0),
      interval_(interval),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(double fraction, std::uint64_t steps, const std::string& detail,
                      bool eta_is_bound) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < (tty_ ? 0.25 : interval_)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? steps / elapsed : 0.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  const std::string line =
      fmt::format("{:5.1f}%  {}  {:.0f} steps/s  ETA {}{}", 100.0 * fraction, detail, rate,
                  eta_is_bound ? "<= " : "", format_duration(eta));
  if (tty_)
    std::fprintf(stderr, "\r%-79s", line.c_str());
  else
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish(std::uint64_t steps, const std::string& detail) {
  if (quiet_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string line =
      fmt::format("100.0%  {}  {} steps in {}", detail, steps, format_duration(elapsed));
  if (tty_ && printed_)
    std::fprintf(stderr, "\r%-79s\n", line.c_str());
  else
    std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace fiberdem
