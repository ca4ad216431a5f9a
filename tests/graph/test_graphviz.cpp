// Graphviz export: the dot text names every element, junction, bond and component
// cluster of the model, and `dot -Tsvg` accepts it (skipped when Graphviz is absent).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bondsim/graph/graphviz.h"
#include "bondsim/graph/load_model.h"

namespace {

namespace fs = std::filesystem;

std::string model_path() { return std::string(BONDSIM_TEST_MODELS) + "/drive.bgm"; }

// Occurrences of `what` in `s`.  (No std::regex: GCC 12 warns inside it under ASan.)
int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

// Lines declaring a node: "n<digits> [" after the indentation.
int node_lines(const std::string& dot) {
  std::istringstream in(dot);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    const std::size_t b = line.find_first_not_of(' ');
    if (b == std::string::npos || line[b] != 'n') continue;
    std::size_t i = b + 1;
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
    if (i > b + 1 && line.compare(i, 2, " [") == 0) ++n;
  }
  return n;
}

TEST(Graphviz, NodesBondsAndClusters) {
  const auto lm = bondsim::graph::load_model(model_path(), {});
  const std::string dot = bondsim::graph::to_dot(lm.graph, lm.system.name);
  EXPECT_EQ(dot.rfind("digraph \"drive\" {", 0), 0u);
  EXPECT_EQ(node_lines(dot), static_cast<int>(lm.graph.nodes.size()));
  EXPECT_EQ(count(dot, " -> n"), static_cast<int>(lm.graph.bonds.size()));
  EXPECT_EQ(lm.graph.bonds.size(), 9u);
  EXPECT_NE(dot.find("subgraph cluster_1 {"), std::string::npos);
  EXPECT_NE(dot.find("label=\"motor : Motor\""), std::string::npos);
  EXPECT_NE(dot.find("label=\"load : Load\""), std::string::npos);
  EXPECT_NE(dot.find("label=\"GY:emf\""), std::string::npos);
  EXPECT_NE(dot.find("label=\"I:rotor\""), std::string::npos);
  EXPECT_NE(dot.find("xlabel=\"current\""), std::string::npos);
  // The vector bond behind the gear is drawn thick with its dimension.
  EXPECT_EQ(count(dot, "penwidth=2.2, label=\"3\""), 3);
  // Every bond of this model has one power direction: no undirected edges.
  EXPECT_EQ(dot.find("dir=none"), std::string::npos);
  EXPECT_EQ(dot.find("dir=both"), std::string::npos);
}

TEST(Graphviz, BondsAgainstEachOtherAtAPortMergeIntoOneDirection) {
  // Both half-arrows point away from the port: merging reverses one segment, so the
  // bond is drawn as one arrow, r -> a (the elements see it in their own directions).
  const auto lm = bondsim::graph::load_model_text(R"(
component Sink { port p; R r (1); bond p -> r; }
model m { Se a (e = 1); Sink s; bond s.p -> a; }
)", "m.bgm", {});
  ASSERT_EQ(lm.graph.bonds.size(), 1u);
  const auto& b = lm.graph.bonds[0];
  EXPECT_EQ(lm.graph.nodes[static_cast<std::size_t>(b.a.node)].path, "s.r");
  EXPECT_EQ(lm.graph.nodes[static_cast<std::size_t>(b.b.node)].path, "a");
  const std::string dot = bondsim::graph::to_dot(lm.graph, "m");
  EXPECT_EQ(dot.find("dir=both"), std::string::npos) << dot;
  EXPECT_EQ(dot.find("dir=none"), std::string::npos) << dot;
}

TEST(Graphviz, DotAcceptsTheText) {
  if (std::system("command -v dot > /dev/null 2>&1") != 0) GTEST_SKIP() << "Graphviz dot not installed";
  const auto lm = bondsim::graph::load_model(model_path(), {});
  const fs::path dir = fs::temp_directory_path() / ("bondsim_dot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "g.dot") << bondsim::graph::to_dot(lm.graph, lm.system.name);
  const std::string cmd = "dot -Tsvg -o " + (dir / "g.svg").string() + " " + (dir / "g.dot").string() + " 2> " +
                          (dir / "err.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream svg(dir / "g.svg");
  std::stringstream ss;
  ss << svg.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
  EXPECT_NE(ss.str().find("GY:emf"), std::string::npos);
  std::ifstream err(dir / "err.txt");
  std::stringstream es;
  es << err.rdbuf();
  EXPECT_EQ(es.str(), "") << "dot warnings";
  fs::remove_all(dir);
}

}  // namespace
