// Hopcroft-Karp maximum matching (dae/matching.h) against an independent brute force on
// small random graphs, and the singular parts on graphs whose answer is known.
#include <gtest/gtest.h>

#include <random>

#include "bondsim/dae/matching.h"

using namespace bondsim::dae;

namespace {

// Exhaustive maximum matching size: try every column (or none) for each row.
std::size_t brute_force(const Bipartite& g, std::size_t row, std::vector<bool>& used) {
  if (row == g.rows) return 0;
  std::size_t best = brute_force(g, row + 1, used);
  for (std::uint32_t c : g.row_cols[row])
    if (!used[c]) {
      used[c] = true;
      best = std::max(best, 1 + brute_force(g, row + 1, used));
      used[c] = false;
    }
  return best;
}

void expect_valid(const Bipartite& g, const Matching& m) {
  std::size_t count = 0;
  for (std::size_t r = 0; r < g.rows; ++r) {
    const auto c = m.row_to_col[r];
    if (c == Matching::kNone) continue;
    ++count;
    const auto& adj = g.row_cols[r];
    EXPECT_NE(std::find(adj.begin(), adj.end(), static_cast<std::uint32_t>(c)), adj.end());
    EXPECT_EQ(m.col_to_row[static_cast<std::size_t>(c)], static_cast<std::int64_t>(r));
  }
  EXPECT_EQ(count, m.size);
}

}  // namespace

TEST(Matching, MaximumOnRandomGraphsEqualsBruteForce) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    Bipartite g;
    g.rows = 1 + rng() % 8;
    g.cols = 1 + rng() % 8;
    g.row_cols.resize(g.rows);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double density = 0.1 + 0.4 * unit(rng);
    for (std::size_t r = 0; r < g.rows; ++r)
      for (std::uint32_t c = 0; c < g.cols; ++c)
        if (unit(rng) < density) g.row_cols[r].push_back(c);
    const Matching m = maximum_matching(g);
    expect_valid(g, m);
    std::vector<bool> used(g.cols, false);
    EXPECT_EQ(m.size, brute_force(g, 0, used)) << "trial " << trial;
  }
}

TEST(Matching, LongChainNeedsLongAugmentingPaths) {
  // Row i touches columns i and i+1, except the last row, which touches only column 0:
  // the greedy start takes columns 0..n-2, and the last row needs a path through all.
  const std::size_t n = 5000;
  Bipartite g;
  g.rows = g.cols = n;
  g.row_cols.resize(n);
  for (std::uint32_t i = 0; i + 1 < n; ++i) g.row_cols[i] = {i, i + 1};
  g.row_cols[n - 1] = {0};
  const Matching m = maximum_matching(g);
  EXPECT_TRUE(m.perfect());
  expect_valid(g, m);
}

TEST(Matching, SingularPartsNameOverAndUnderDeterminedSets) {
  // Rows 0-2 use only columns 0-1 (over-determined); column 3 and 4 share row 3 alone
  // (under-determined); row 4 / column 2 is a healthy 1x1 block.
  Bipartite g;
  g.rows = g.cols = 5;
  g.row_cols = {{0, 1}, {0}, {1}, {3, 4}, {2}};
  const Matching m = maximum_matching(g);
  EXPECT_EQ(m.size, 4u);
  const SingularParts p = singular_parts(g, m);
  EXPECT_EQ(p.over_rows, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(p.over_cols, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(p.under_rows, (std::vector<std::uint32_t>{3}));
  EXPECT_EQ(p.under_cols, (std::vector<std::uint32_t>{3, 4}));
  EXPECT_EQ(p.unmatched_rows.size(), 1u);
  EXPECT_EQ(p.unmatched_cols.size(), 1u);
}
