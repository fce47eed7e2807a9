// Progress on the terminal: a line rewritten in place on a TTY, one plain line every
// few seconds otherwise (logs of batch jobs stay readable).
#pragma once

#include <chrono>
#include <string>

namespace fiberdem {

class Progress {
 public:
  /// quiet = print nothing; interval = seconds between plain lines when not on a TTY.
  explicit Progress(bool quiet, double interval = 5.0);
  /// fraction in [0, 1]; detail is a short text such as "t = 0.12 s". eta_is_bound: the
  /// fraction is of a limit, not of the work (a phase that ends when a criterion holds,
  /// such as preparation), so the ETA is printed as an upper bound "ETA <= ...".
  void update(double fraction, std::uint64_t steps_done, const std::string& detail,
              bool eta_is_bound = false);
  /// Ends the progress line.
  void finish(std::uint64_t steps_done, const std::string& detail);

 private:
  bool quiet_, tty_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

/// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace fiberdem
