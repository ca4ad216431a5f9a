#include "bondsim/dae/structure.h"

#include "diagnostics/source_error.h"

namespace bondsim::dae {

namespace {

constexpr std::size_t kMaxListed = 24;

std::string count(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string names(const std::vector<std::uint32_t>& cols, const std::vector<UnknownInfo>& u) {
  std::string s;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i == kMaxListed) return s + ", ... (" + std::to_string(cols.size()) + " in all)";
    if (i) s += ", ";
    s += u[cols[i]].name;
  }
  return s.empty() ? "none" : s;
}

void list_equations(const std::vector<std::uint32_t>& rows, const Bipartite& g,
                    const std::vector<EquationInfo>& eqs, std::vector<std::string>& notes) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i == kMaxListed) {
      notes.push_back("... and " + std::to_string(rows.size() - kMaxListed) + " more equations");
      return;
    }
    const EquationInfo& e = eqs[rows[i]];
    std::string n = location_prefix(e.where) + "equation of " + e.origin + ": " + e.text;
    if (g.row_cols[rows[i]].empty()) n += "  (no unknown left in it: redundant or contradictory)";
    notes.push_back(std::move(n));
    for (const EquationInfo& a : e.through)
      notes.push_back("  " + location_prefix(a.where) + "equation of " + a.origin + ": " + a.text +
                      " (an alias substituted into the one above)");
  }
}

// The earliest source location among the rows and the aliases they went through: the
// first place in the model text where the conflict shows.
SourceLoc earliest(const std::vector<std::uint32_t>& rows, const std::vector<EquationInfo>& eqs) {
  SourceLoc best;
  auto consider = [&](const SourceLoc& w) {
    if (w.file.empty()) return;
    if (best.file.empty() || (w.file == best.file && (w.line < best.line ||
                                                      (w.line == best.line && w.column < best.column))))
      best = w;
  };
  for (std::uint32_t r : rows) {
    consider(eqs[r].where);
    for (const EquationInfo& a : eqs[r].through) consider(a.where);
  }
  return best;
}


}  // namespace

Matching check_structure(const Bipartite& g, const std::vector<EquationInfo>& eqs,
                         const std::vector<UnknownInfo>& unknowns) {
  Matching m = maximum_matching(g);
  if (m.perfect()) return m;
  const SingularParts p = singular_parts(g, m);
  std::vector<std::string> notes;
  std::string message = "structurally singular system (" + std::to_string(g.rows) +
                        " equations, " + std::to_string(g.cols) + " unknowns): ";
  SourceLoc where;
  if (!p.over_rows.empty()) {
    message += count(p.over_rows.size(), "equation") + " constrain only " +
               count(p.over_cols.size(), "unknown") + " (" + names(p.over_cols, unknowns) + ")";
    where = earliest(p.over_rows, eqs);
    notes.push_back("over-determined equations:");
    list_equations(p.over_rows, g, eqs, notes);
  }
  if (!p.under_cols.empty()) {
    if (!p.over_rows.empty()) message += "; and ";
    message += "unknowns not determined by any equation: " + names(p.unmatched_cols, unknowns);
    if (p.over_rows.empty()) {
      where = earliest(p.under_rows, eqs);
      if (where.file.empty() && !p.unmatched_cols.empty())
        where = unknowns[p.unmatched_cols.front()].where;
    }
    notes.push_back("under-determined part: " + count(p.under_rows.size(), "equation") + " for " +
                    count(p.under_cols.size(), "unknown") + " (" + names(p.under_cols, unknowns) +
                    ")");
    list_equations(p.under_rows, g, eqs, notes);
  }
  message += ", expected one equation for each unknown in every part of the model";
  throw SourceError(where, message, notes);
}

}  // namespace bondsim::dae
