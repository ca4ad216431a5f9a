#include "bondsim/sinks/event_log.h"

#include <cstdio>
#include <stdexcept>

namespace bondsim::sinks {

EventLog::EventLog(const std::string& path) : out_(path) {
  if (!out_) throw std::runtime_error("cannot create events file " + path);
  out_ << "t_s,event\n";
}

void EventLog::event(double t, const std::string& what) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", t);
  // The relation's text may hold commas: quoted, with quotes doubled (RFC 4180).
  std::string quoted = "\"";
  for (char c : what) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  out_ << b << ',' << quoted << "\"\n";
}

void EventLog::end(solve::RunEnd, double) { out_.flush(); }

}  // namespace bondsim::sinks
