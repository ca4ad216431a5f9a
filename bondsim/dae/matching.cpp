#include "bondsim/dae/matching.h"

#include <algorithm>
#include <deque>
#include <limits>

namespace bondsim::dae {

Matching maximum_matching(const Bipartite& g) {
  Matching m;
  m.row_to_col.assign(g.rows, Matching::kNone);
  m.col_to_row.assign(g.cols, Matching::kNone);
  // Greedy start: most rows of a bond-graph system match on first sight.
  for (std::size_t r = 0; r < g.rows; ++r)
    for (std::uint32_t c : g.row_cols[r])
      if (m.col_to_row[c] == Matching::kNone) {
        m.row_to_col[r] = c;
        m.col_to_row[c] = static_cast<std::int64_t>(r);
        ++m.size;
        break;
      }

  constexpr std::size_t kInf = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> dist(g.rows);
  std::vector<std::size_t> next_edge(g.rows);
  for (;;) {
    // BFS from the free rows builds the layered graph.
    std::deque<std::size_t> queue;
    for (std::size_t r = 0; r < g.rows; ++r) {
      dist[r] = m.row_to_col[r] == Matching::kNone ? 0 : kInf;
      if (dist[r] == 0) queue.push_back(r);
    }
    bool found = false;
    while (!queue.empty()) {
      const std::size_t r = queue.front();
      queue.pop_front();
      for (std::uint32_t c : g.row_cols[r]) {
        const std::int64_t r2 = m.col_to_row[c];
        if (r2 == Matching::kNone) {
          found = true;
        } else if (dist[static_cast<std::size_t>(r2)] == kInf) {
          dist[static_cast<std::size_t>(r2)] = dist[r] + 1;
          queue.push_back(static_cast<std::size_t>(r2));
        }
      }
    }
    if (!found) break;
    // DFS along the layers from every free row, with an explicit stack.
    std::fill(next_edge.begin(), next_edge.end(), 0);
    for (std::size_t root = 0; root < g.rows; ++root) {
      if (m.row_to_col[root] != Matching::kNone) continue;
      std::vector<std::size_t> path{root};  // rows on the current alternating path
      while (!path.empty()) {
        const std::size_t r = path.back();
        bool advanced = false;
        while (next_edge[r] < g.row_cols[r].size()) {
          const std::uint32_t c = g.row_cols[r][next_edge[r]];
          const std::int64_t r2 = m.col_to_row[c];
          if (r2 == Matching::kNone) {
            // Augment: flip the matching along the path, last row takes c.
            std::uint32_t col = c;
            for (std::size_t i = path.size(); i-- > 0;) {
              const std::size_t pr = path[i];
              const std::int64_t prev = m.row_to_col[pr];
              m.row_to_col[pr] = col;
              m.col_to_row[col] = static_cast<std::int64_t>(pr);
              if (prev == Matching::kNone) break;
              col = static_cast<std::uint32_t>(prev);
            }
            ++m.size;
            path.clear();
            advanced = true;
            break;
          }
          const auto r2u = static_cast<std::size_t>(r2);
          if (dist[r2u] == dist[r] + 1) {
            ++next_edge[r];
            path.push_back(r2u);
            advanced = true;
            break;
          }
          ++next_edge[r];
        }
        if (!advanced) {  // dead end: drop r from the layered graph
          dist[r] = kInf;
          path.pop_back();
        }
      }
    }
  }
  return m;
}

SingularParts singular_parts(const Bipartite& g, const Matching& m) {
  SingularParts parts;
  std::vector<std::vector<std::uint32_t>> col_rows(g.cols);
  for (std::size_t r = 0; r < g.rows; ++r)
    for (std::uint32_t c : g.row_cols[r]) col_rows[c].push_back(static_cast<std::uint32_t>(r));

  // Over-determined: from free rows, row -> any column -> the row matched to it.
  std::vector<bool> row_seen(g.rows, false), col_seen(g.cols, false);
  std::deque<std::uint32_t> queue;
  for (std::size_t r = 0; r < g.rows; ++r)
    if (m.row_to_col[r] == Matching::kNone) {
      parts.unmatched_rows.push_back(static_cast<std::uint32_t>(r));
      row_seen[r] = true;
      queue.push_back(static_cast<std::uint32_t>(r));
    }
  while (!queue.empty()) {
    const std::uint32_t r = queue.front();
    queue.pop_front();
    parts.over_rows.push_back(r);
    for (std::uint32_t c : g.row_cols[r]) {
      if (col_seen[c]) continue;
      col_seen[c] = true;
      parts.over_cols.push_back(c);
      const std::int64_t r2 = m.col_to_row[c];
      if (r2 != Matching::kNone && !row_seen[static_cast<std::size_t>(r2)]) {
        row_seen[static_cast<std::size_t>(r2)] = true;
        queue.push_back(static_cast<std::uint32_t>(r2));
      }
    }
  }

  // Under-determined: from free columns, column -> any row -> the column matched to it.
  std::fill(row_seen.begin(), row_seen.end(), false);
  std::fill(col_seen.begin(), col_seen.end(), false);
  for (std::size_t c = 0; c < g.cols; ++c)
    if (m.col_to_row[c] == Matching::kNone) {
      parts.unmatched_cols.push_back(static_cast<std::uint32_t>(c));
      col_seen[c] = true;
      queue.push_back(static_cast<std::uint32_t>(c));
    }
  while (!queue.empty()) {
    const std::uint32_t c = queue.front();
    queue.pop_front();
    parts.under_cols.push_back(c);
    for (std::uint32_t r : col_rows[c]) {
      if (row_seen[r]) continue;
      row_seen[r] = true;
      parts.under_rows.push_back(r);
      const std::int64_t c2 = m.row_to_col[r];
      if (c2 != Matching::kNone && !col_seen[static_cast<std::size_t>(c2)]) {
        col_seen[static_cast<std::size_t>(c2)] = true;
        queue.push_back(static_cast<std::uint32_t>(c2));
      }
    }
  }
  for (auto* v : {&parts.over_rows, &parts.over_cols, &parts.under_rows, &parts.under_cols})
    std::sort(v->begin(), v->end());
  return parts;
}

}  // namespace bondsim::dae
