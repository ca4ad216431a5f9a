// The run loop's clock for rows and exchanges (bondsim/solve/output_clock.h), against
// time grids worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "bondsim/solve/output_clock.h"

namespace {

using bondsim::solve::OutputClock;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> rows(OutputClock c) {
  std::vector<double> t;
  while (!c.outputs_done()) {
    t.push_back(c.next_output());
    c.output_done();
  }
  return t;
}

TEST(OutputClock, RowsAreComputedOnTheGridNotAccumulated) {
  // 25 s every 1 ms: accumulating 0.001 drifts by ~1e-12 s over 25000 additions; the
  // clock's rows are t0 + k dt in one multiplication each, the last exactly t_end.
  const std::vector<double> t = rows(OutputClock(0.0, 25.0, 0.001, false, 0.0));
  ASSERT_EQ(t.size(), 25000u);
  double accumulated = 0.0;
  bool drifted = false;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    EXPECT_EQ(t[k], static_cast<double>(k + 1) * 0.001) << "row " << k + 1;
    accumulated += 0.001;
    drifted = drifted || accumulated != t[k];
  }
  EXPECT_TRUE(drifted);  // the grid this clock avoids is really a different one
  EXPECT_EQ(t.back(), 25.0);
}

TEST(OutputClock, TheLastRowIsTheEndItself) {
  // 3 * 0.1 is 0.30000000000000004 in doubles, past t_end by an ulp: it is t_end.
  EXPECT_EQ(rows(OutputClock(0.0, 0.3, 0.1, false, 0.0)), (std::vector<double>{0.1, 0.2, 0.3}));
  // A run that is not a whole number of intervals ends with a short one.
  EXPECT_EQ(rows(OutputClock(0.0, 0.25, 0.1, false, 0.0)), (std::vector<double>{0.1, 0.2, 0.25}));
  // A start other than 0 shifts the grid.
  EXPECT_EQ(rows(OutputClock(1.0, 1.5, 0.25, false, 0.0)), (std::vector<double>{1.25, 1.5}));
}

TEST(OutputClock, AnEmptyRunHasNoRows) {
  const OutputClock c(2.0, 2.0, 0.1, true, 0.0);
  EXPECT_TRUE(c.outputs_done());
  EXPECT_EQ(c.next_output(), kInf);
  EXPECT_EQ(c.next_exchange(), kInf);  // exchanges with the rows: none either
}

TEST(OutputClock, WithoutAnExchangeThereAreNoExchangeTimes) {
  const OutputClock c(0.0, 1.0, 0.1, false, 0.05);
  EXPECT_EQ(c.next_exchange(), kInf);
}

TEST(OutputClock, ExchangesGoWithTheRowsUnlessTheyHaveAnInterval) {
  OutputClock with_rows(0.0, 0.3, 0.1, true, 0.0);
  std::vector<double> seen;
  while (!with_rows.outputs_done()) {
    EXPECT_EQ(with_rows.next_exchange(), with_rows.next_output());
    seen.push_back(with_rows.next_exchange());
    with_rows.exchange_done();
    with_rows.output_done();
  }
  EXPECT_EQ(seen, (std::vector<double>{0.1, 0.2, 0.3}));

  // Rows every 0.5 s, exchanges every 0.375 s (binary fractions: every grid time is
  // exact): the merged sequence of both grids, in the order the run loop takes them (the
  // smaller time first; at a common time the exchange, then the row).
  OutputClock own(0.0, 1.5, 0.5, true, 0.375);
  std::vector<double> order;
  std::vector<char> kind;
  while (!own.outputs_done()) {
    const double to = own.next_output(), tx = own.next_exchange();
    const double te = std::min(to, tx);
    order.push_back(te);
    if (te == tx) {
      kind.push_back('x');
      own.exchange_done();
    }
    if (te == to) {
      kind.push_back('o');
      own.output_done();
    }
  }
  EXPECT_EQ(order, (std::vector<double>{0.375, 0.5, 0.75, 1.0, 1.125, 1.5}));
  EXPECT_EQ(kind, (std::vector<char>{'x', 'o', 'x', 'o', 'x', 'x', 'o'}));
  // The exchange grid goes on after the rows are done (the loop stops with the rows).
  EXPECT_EQ(own.next_exchange(), 1.875);
}

TEST(OutputClock, InsideAStepUpToItsEndOrStrictlyBeforeARoot) {
  const double ulp = std::numeric_limits<double>::epsilon();
  // An ordinary step end takes the rows at it, up to 64 ulps past.
  EXPECT_TRUE(OutputClock::inside_step(1.0, 1.0, false));
  EXPECT_TRUE(OutputClock::inside_step(1.0 + 32 * ulp, 1.0, false));
  EXPECT_FALSE(OutputClock::inside_step(1.0 + 128 * ulp, 1.0, false));
  // A root takes only those before it, by more than 64 ulps: a row at the root (up to
  // rounding) shows the state after the event.
  EXPECT_FALSE(OutputClock::inside_step(1.0, 1.0, true));
  EXPECT_FALSE(OutputClock::inside_step(1.0 - 32 * ulp, 1.0, true));
  EXPECT_TRUE(OutputClock::inside_step(1.0 - 128 * ulp, 1.0, true));
  // The slack is relative above 1 s and absolute below.
  EXPECT_TRUE(OutputClock::inside_step(1000.0 + 1e-12, 1000.0, false));
  EXPECT_FALSE(OutputClock::inside_step(1e-3 + 1e-13, 1e-3, false));
  EXPECT_FALSE(OutputClock::inside_step(kInf, 1.0, false));  // no more rows
}

TEST(OutputClock, FirstStepTargetIsTheNextRowButNeverTheCurrentTime) {
  OutputClock c(0.0, 1.0, 0.1, false, 0.0);
  EXPECT_EQ(c.first_step_target(0.0, 1.0), 0.1);
  EXPECT_EQ(c.first_step_target(0.0, 0.05), 0.05);  // not past the stop time
  c.output_done();                                   // the next row is at 0.2
  EXPECT_EQ(c.first_step_target(0.2, 1.0), 1.0);     // a restart at the row's time
  EXPECT_EQ(c.first_step_target(0.2 - 1e-8, 1.0), 1.0);  // within 1e-6 dt of it
  EXPECT_EQ(c.first_step_target(0.2 - 1e-6, 1.0), 0.2);  // beyond that: the row
}

}  // namespace
