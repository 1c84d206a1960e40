// The progress lines of long runs (io/progress.hpp): their text and arithmetic, with values
// worked out by hand, and the clock read only every so many steps.
#include "io/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace vdem;

TEST(Progress, DurationsForPeople) {
  EXPECT_EQ(format_duration(0.44), "0.4s");
  EXPECT_EQ(format_duration(12.34), "12.3s");
  EXPECT_EQ(format_duration(59.96), "1m00s"); // 60.0 s, not "60.0s"
  EXPECT_EQ(format_duration(185.0), "3m05s");
  EXPECT_EQ(format_duration(3725.0), "1h02m"); // 1 h 2 min 5 s, to the minute
  EXPECT_EQ(format_duration(7199.6), "2h00m");
  EXPECT_EQ(format_duration(-1.0), "?");
  EXPECT_EQ(format_duration(std::nan("")), "?");
}

TEST(Progress, RatesForPeople) {
  EXPECT_EQ(format_rate(950.0), "950");
  EXPECT_EQ(format_rate(12345.0), "12.3k");
  EXPECT_EQ(format_rate(4.56e6), "4.56M");
  EXPECT_EQ(format_rate(std::nan("")), "?");
}

TEST(Progress, TimeLeftAtTheSamePace) {
  // A quarter done in 10 s: three quarters to go take 30 s.
  EXPECT_DOUBLE_EQ(time_left(10.0, 0.25), 30.0);
  EXPECT_DOUBLE_EQ(time_left(10.0, 1.0), 0.0);
  EXPECT_TRUE(std::isnan(time_left(10.0, 0.0)));
  EXPECT_EQ(count_progress(3, 12, 4.0), "elapsed 4.0s, left ~12.0s");
  EXPECT_EQ(count_progress(0, 12, 0.5), "elapsed 0.5s, left ~?");
}

TEST(Progress, RunLine) {
  // 0.125 of 0.5 s simulated (25 %) in 75 s wall and 9e7 steps: 1.2e6 steps/s, and the other
  // 75 % take 3 x 75 s = 225 s = 3 min 45 s.
  const RunState s{75.0, 0.125, 0.0, 0.5, 90'000'000};
  EXPECT_DOUBLE_EQ(fraction_done(s), 0.25);
  EXPECT_EQ(run_progress(s),
            "t = 0.125 / 0.5 s (25.0 %), 1.2M steps/s, elapsed 1m15s, left ~3m45s");
}

TEST(Progress, RunLineFromALaterStart) {
  // From t = 1 to 3 s, now at 1.5: a quarter of the way, after 2 s wall and 5000 steps.
  const RunState s{2.0, 1.5, 1.0, 3.0, 5000};
  EXPECT_DOUBLE_EQ(fraction_done(s), 0.25);
  EXPECT_EQ(run_progress(s), "t = 1.5 / 3 s (25.0 %), 2.5k steps/s, elapsed 2.0s, left ~6.0s");
  // Past the end (the last step may overshoot): 100 %, nothing left.
  EXPECT_DOUBLE_EQ(fraction_done(RunState{2.0, 3.0000001, 1.0, 3.0, 5000}), 1.0);
}

TEST(Progress, ModeFollowsTheStream) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(progress_mode_for(f, false), ProgressMode::Lines); // a file is not a terminal
  EXPECT_EQ(progress_mode_for(f, true), ProgressMode::Off);
  EXPECT_EQ(progress_mode_for(nullptr, false), ProgressMode::Off);
  std::fclose(f);
}

namespace {
std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;)
    s += static_cast<char>(c);
  return s;
}
} // namespace

TEST(Progress, ReadsTheClockRarelyAndPrintsNothingEarly) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    RunProgress p(f, ProgressMode::Lines, 0.0, 1.0, 0, 10.0);
    // A million fast steps: the stride between clock reads grows well beyond one step.
    for (long i = 1; i <= 1'000'000; ++i)
      p.step(i, i * 1e-7);
    EXPECT_GT(p.stride(), 1000);
    p.finish(1'000'000, 0.1);
  }
  EXPECT_EQ(contents(f), ""); // well under 10 s: no line, and none at the end off a terminal
  std::fclose(f);
}

TEST(Progress, TerminalLineIsClosedAtTheEnd) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    RunProgress p(f, ProgressMode::Terminal, 0.0, 1.0, 0);
    p.finish(10, 1.0); // nothing printed yet, so nothing to close
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}
