#pragma once
// Progress of a long run on stderr: the text of the lines (pure functions of the elapsed wall
// time and how far the run is, so they can be tested), and RunProgress, which a run's observer
// calls after every step. It reads the clock only every so many steps (adapted so a read happens
// about every 0.1 s of wall time), so per step it costs a decrement and a branch.
//
// On a terminal the line is rewritten in place (carriage return) a few times a second; elsewhere
// (a log file, a pipe) a plain line is printed every `line_interval` seconds, never more than one
// per second.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace vdem {

// A duration for people: "0.4s", "12.3s", "3m05s", "1h02m"; "?" when unknown (NaN, infinite or
// negative).
inline std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0)
    return "?";
  if (seconds < 59.95)
    return fmt::format("{:.1f}s", seconds);
  const long s = std::lround(seconds);
  if (s < 3600)
    return fmt::format("{}m{:02}s", s / 60, s % 60);
  const long m = (s + 30) / 60; // to the nearest minute
  return fmt::format("{}h{:02}m", m / 60, m % 60);
}

// A rate for people: "950", "12.3k", "4.56M".
inline std::string format_rate(double per_second) {
  if (!std::isfinite(per_second) || per_second < 0)
    return "?";
  if (per_second >= 1e6)
    return fmt::format("{:.3g}M", per_second / 1e6);
  if (per_second >= 1e3)
    return fmt::format("{:.3g}k", per_second / 1e3);
  return fmt::format("{:.0f}", per_second);
}

// Wall time still to go when `fraction` (0..1] of the work took `elapsed` seconds, at the same
// pace: elapsed (1 - f) / f. NaN while nothing is done.
inline double time_left(double elapsed, double fraction) {
  if (!(fraction > 0))
    return std::nan("");
  return elapsed * (1.0 - std::min(fraction, 1.0)) / fraction;
}

// "elapsed 4.0s, left ~12.0s" after `done` of `total` equal pieces of work.
inline std::string count_progress(int done, int total, double elapsed) {
  const double f = total > 0 ? double(done) / total : 0.0;
  return fmt::format("elapsed {}, left ~{}", format_duration(elapsed),
                     format_duration(time_left(elapsed, f)));
}

// Where a run is, from which its progress line is made.
struct RunState {
  double elapsed = 0.0;    // wall seconds since the run started
  double time = 0.0;       // simulated time now
  double start_time = 0.0; // simulated time when the run started
  double end_time = 0.0;   // simulated time it runs to
  long steps = 0;          // steps taken since the run started
};

inline double fraction_done(const RunState& s) {
  const double span = s.end_time - s.start_time;
  if (!(span > 0))
    return 1.0;
  return std::clamp((s.time - s.start_time) / span, 0.0, 1.0);
}

// "t = 0.125 / 0.5 s (25.0 %), 1.2M steps/s, elapsed 1m15s, left ~3m45s"
inline std::string run_progress(const RunState& s) {
  const double f = fraction_done(s);
  const double rate = s.elapsed > 0 ? s.steps / s.elapsed : std::nan("");
  return fmt::format("t = {:.6g} / {:.6g} s ({:.1f} %), {} steps/s, elapsed {}, left ~{}", s.time,
                     s.end_time, 100.0 * f, format_rate(rate), format_duration(s.elapsed),
                     format_duration(time_left(s.elapsed, f)));
}

enum class ProgressMode {
  Off,      // nothing
  Terminal, // one line rewritten in place
  Lines     // plain lines, every line_interval seconds
};

// Terminal when `out` is a terminal, else Lines; Off when quiet.
inline ProgressMode progress_mode_for(std::FILE* out, bool quiet) {
  if (quiet || !out)
    return ProgressMode::Off;
  return isatty(fileno(out)) ? ProgressMode::Terminal : ProgressMode::Lines;
}

class RunProgress {
public:
  using Clock = std::chrono::steady_clock;

  // A run from simulated time start_time (after start_steps steps) to end_time.
  RunProgress(std::FILE* out, ProgressMode mode, double start_time, double end_time,
              long start_steps = 0, double line_interval = 10.0)
      : out_(out), mode_(out ? mode : ProgressMode::Off), start_time_(start_time),
        end_time_(end_time), start_steps_(start_steps),
        interval_(mode_ == ProgressMode::Terminal ? 0.25 : std::max(1.0, line_interval)),
        start_(Clock::now()), last_check_(start_), last_print_(start_) {}
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;
  ~RunProgress() { end_line(); }

  // After every step: `steps` taken so far (counted from the engine's start), simulated `time`.
  void step(long steps, double time) {
    if (--countdown_ > 0)
      return;
    check(steps, time);
  }

  // The run is over: on a terminal, the line shows where it ended and is closed by a newline.
  void finish(long steps, double time) {
    if (mode_ == ProgressMode::Terminal && printed_)
      print(steps, time, Clock::now());
    end_line();
  }

  // Steps between clock reads now (for tests).
  long stride() const { return stride_; }

private:
  void check(long steps, double time) {
    const Clock::time_point now = Clock::now();
    const double since_check = std::chrono::duration<double>(now - last_check_).count();
    last_check_ = now;
    // Aim at one clock read per ~0.1 s: double the stride while reads come faster than
    // 0.05 s apart, halve it when slower than 0.2 s.
    if (since_check < 0.05 && stride_ < (1L << 26))
      stride_ *= 2;
    else if (since_check > 0.2 && stride_ > 1)
      stride_ /= 2;
    countdown_ = stride_;
    if (mode_ == ProgressMode::Off)
      return;
    if (std::chrono::duration<double>(now - last_print_).count() >= interval_) {
      last_print_ = now;
      print(steps, time, now);
    }
  }

  void print(long steps, double time, Clock::time_point now) {
    const RunState s{std::chrono::duration<double>(now - start_).count(), time, start_time_,
                     end_time_, steps - start_steps_};
    if (mode_ == ProgressMode::Terminal)
      fmt::print(out_, "\r{}\033[K", run_progress(s));
    else
      fmt::print(out_, "progress: {}\n", run_progress(s));
    std::fflush(out_);
    printed_ = true;
  }

  void end_line() {
    if (mode_ == ProgressMode::Terminal && printed_) {
      fmt::print(out_, "\n");
      std::fflush(out_);
      printed_ = false;
    }
  }

  std::FILE* out_;
  ProgressMode mode_;
  double start_time_, end_time_;
  long start_steps_;
  double interval_;
  Clock::time_point start_, last_check_, last_print_;
  long stride_ = 1, countdown_ = 1;
  bool printed_ = false;
};

} // namespace vdem
