// The progress reporter of run, evolve and compare (cli/progress.hpp), on a clock the test drives.
#include "cli/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace btforge::cli {
namespace {

struct FakeClock {
  double now = 100.0;
  ProgressClock clock() {
    return [this] { return now; };
  }
};

ProgressStyle lines(double seconds) {
  ProgressStyle s;
  s.terminal = false;
  s.line_seconds = seconds;
  return s;
}

TEST(Progress, NotATerminalWritesAPlainLineEveryFewSecondsWithTheTimeLeft) {
  FakeClock t;
  std::ostringstream out;
  ProgressReporter p(out, lines(5.0), "run: episode", 1000, 0, t.clock());
  for (int i = 1; i <= 39; ++i) {  // 0.125 s per episode: nothing in the first 5 s
    t.now += 0.125;
    p.update(static_cast<std::uint64_t>(i));
  }
  EXPECT_EQ(out.str(), "");
  for (int i = 40; i <= 80; ++i) {
    t.now += 0.125;
    p.update(static_cast<std::uint64_t>(i), [] { return std::string("7 succeeded"); });
  }
  // One line at 5 s (episode 40) and one at 10 s (episode 80): 960 and 920 episodes left.
  EXPECT_EQ(out.str(),
            "run: episode 40/1000 (4%), 7 succeeded; 5 s elapsed, about 2 min 00 s left\n"
            "run: episode 80/1000 (8%), 7 succeeded; 10 s elapsed, about 1 min 55 s left\n");
  p.finish();  // a plain line needs no ending
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

TEST(Progress, ATerminalLineIsRedrawnInPlaceAndEndedOnce) {
  FakeClock t;
  std::ostringstream out;
  ProgressStyle s;
  s.terminal = true;
  s.redraw_seconds = 1.0;
  {
    ProgressReporter p(out, s, "evolve: generation", 10, 0, t.clock());
    p.update(0);  // drawn at once
    t.now += 0.5;
    p.update(1);  // too soon
    t.now += 0.5;
    p.update(2);
    p.update(10);  // the last count, however soon
    p.finish();
    p.finish();
  }
  EXPECT_EQ(out.str(),
            "\revolve: generation 0/10 (0%); 0 s elapsed\x1b[K"
            "\revolve: generation 2/10 (20%); 1 s elapsed, about 4 s left\x1b[K"
            "\revolve: generation 10/10 (100%); 1 s elapsed\x1b[K\n");
}

TEST(Progress, AResumedRunEstimatesFromItsOwnRate) {
  FakeClock t;
  std::ostringstream out;
  ProgressReporter p(out, lines(1.0), "evolve: generation", 100, 50, t.clock());
  t.now += 10.0;
  p.update(60);  // 10 generations in 10 s: 40 left
  EXPECT_EQ(out.str(), "evolve: generation 60/100 (60%); 10 s elapsed, about 40 s left\n");
}

TEST(Progress, NoTimeLeftFromLessThanASecondOfWork) {
  FakeClock t;
  std::ostringstream out;
  const ProgressReporter p(out, lines(5.0), "compare: evaluation episode", 100000, 0, t.clock());
  EXPECT_EQ(p.line(1, "", t.now + 0.001), "compare: evaluation episode 1/100000 (0%); 0 s elapsed");
  EXPECT_EQ(p.line(1000, "", t.now + 1.0),
            "compare: evaluation episode 1000/100000 (1%); 1 s elapsed, about 1 min 39 s left");
}

// plan's work has no total: the count alone, with no share and no time left.
TEST(Progress, AnUnknownTotalShowsTheCountAlone) {
  FakeClock t;
  std::ostringstream out;
  const ProgressReporter p(out, lines(5.0), "plan: work", 0, 0, t.clock());
  EXPECT_EQ(p.line(123456, "pabt", t.now + 12.0), "plan: work 123456, pabt; 12 s elapsed");
}

TEST(Progress, QuietWritesNothingAndNeverReadsTheClock) {
  int reads = 0;
  std::ostringstream out;
  ProgressStyle s = lines(0.0);
  s.enabled = false;
  ProgressReporter p(out, s, "x", 10, 0, [&reads] { return static_cast<double>(++reads); });
  for (std::uint64_t i = 0; i < 10; ++i) p.update(i);
  p.finish();
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(reads, 0);
}

TEST(Progress, DurationsReadAsAPersonSaysThem) {
  EXPECT_EQ(duration_text(0.4), "0 s");
  EXPECT_EQ(duration_text(59.4), "59 s");
  EXPECT_EQ(duration_text(185), "3 min 05 s");
  EXPECT_EQ(duration_text(7620), "2 h 07 min");
  EXPECT_EQ(duration_text(-3), "0 s");
}

}  // namespace
}  // namespace btforge::cli
