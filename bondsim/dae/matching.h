#pragma once
// Bipartite maximum matching between equations (rows) and unknowns (columns), and the
// structurally singular parts of the Dulmage-Mendelsohn decomposition that explain a
// failed matching: the over-determined part (equations left unmatched and everything
// reachable from them by alternating paths) and the under-determined part (unknowns
// left unmatched, likewise).

#include <cstdint>
#include <vector>

namespace bondsim::dae {

struct Bipartite {
  std::size_t rows = 0, cols = 0;
  std::vector<std::vector<std::uint32_t>> row_cols;  // adjacency, per row
};

struct Matching {
  static constexpr std::int64_t kNone = -1;
  std::vector<std::int64_t> row_to_col, col_to_row;
  std::size_t size = 0;
  bool perfect() const { return size == row_to_col.size() && size == col_to_row.size(); }
};

// Hopcroft-Karp: O(E sqrt(V)); iterative, so long chains do not deepen the stack.
Matching maximum_matching(const Bipartite& g);

struct SingularParts {
  // Over-determined: more equations than unknowns they contain.
  std::vector<std::uint32_t> over_rows, over_cols;
  // Under-determined: more unknowns than equations that contain them.
  std::vector<std::uint32_t> under_rows, under_cols;
  std::vector<std::uint32_t> unmatched_rows, unmatched_cols;
};

SingularParts singular_parts(const Bipartite& g, const Matching& m);

}  // namespace bondsim::dae
