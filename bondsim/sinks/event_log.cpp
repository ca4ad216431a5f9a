#include "bondsim/sinks/event_log.h"

#include <cstdio>
#include <stdexcept>

namespace bondsim::sinks {

EventLog::EventLog(const std::string& path) : out_(path) {
  if (!out_) throw std::runtime_error("cannot create events file " + path);
  out_ << "t_s,location,relation,direction\n";
}

namespace {
// A field that may hold commas (a relation, a path): quoted, quotes doubled (RFC 4180).
std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

void EventLog::relation_event(const solve::RelationEvent& e) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", e.t);
  out_ << b << ',' << quoted(e.where) << ',' << quoted(e.relation) << ','
       << (e.became_true ? "became true" : "became false") << '\n';
}

void EventLog::end(solve::RunEnd, double) { out_.flush(); }

}  // namespace bondsim::sinks
