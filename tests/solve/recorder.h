#pragma once
// An Observer that keeps every sample and event, for the solver tests.

#include <string>
#include <utility>
#include <vector>

#include "bondsim/solve/observer.h"

namespace bondsim::test {

class Recorder : public solve::Observer {
 public:
  std::vector<std::string> columns;
  std::vector<double> t;
  std::vector<std::vector<double>> rows;
  std::vector<std::pair<double, std::string>> events;
  solve::RunEnd how = solve::RunEnd::Failed;
  bool ended = false;

  void begin(const solve::RunHeader& h) override { columns = h.columns; }
  void sample(const solve::Sample& s) override {
    t.push_back(s.t);
    rows.emplace_back(s.outputs.begin(), s.outputs.end());
  }
  void event(double time, const std::string& what) override { events.emplace_back(time, what); }
  void end(solve::RunEnd e, double) override {
    how = e;
    ended = true;
  }

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    return columns.size();
  }
  double at(std::size_t row, const std::string& name) const { return rows[row][column(name)]; }
};

}  // namespace bondsim::test
