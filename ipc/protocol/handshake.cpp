#include "ipc/protocol/handshake.h"

#include <algorithm>
#include <set>

namespace bondsim::ipc {

namespace {

// "a, b, c" with at most `limit` items, so a message stays one readable line.
std::string list(const std::vector<std::string>& items, std::size_t limit = 12) {
  if (items.empty()) return "(none)";
  std::string s;
  for (std::size_t i = 0; i < items.size() && i < limit; ++i) {
    if (i) s += ", ";
    s += items[i];
  }
  if (items.size() > limit) s += ", ... (" + std::to_string(items.size()) + " in all)";
  return s;
}

std::vector<std::string> names_of(const std::vector<Signal>& signals) {
  std::vector<std::string> n;
  for (const auto& s : signals) n.push_back(s.name);
  return n;
}

std::optional<std::string> check_signal_names(const std::vector<Signal>& signals) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < signals.size(); ++i) {
    if (signals[i].name.empty()) return "signal " + std::to_string(i + 1) + " has an empty name";
    if (!seen.insert(signals[i].name).second) {
      return "signal name '" + signals[i].name + "' appears twice";
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_units(const std::vector<Signal>& signals,
                                       const std::vector<std::string>& joint_units,
                                       const std::string& server) {
  if (signals.size() != joint_units.size()) {
    return "the client sends " + std::to_string(signals.size()) + " signals (" +
           list(names_of(signals)) + "), expected " + std::to_string(joint_units.size()) +
           ", one per joint of " + server;
  }
  for (std::size_t i = 0; i < signals.size(); ++i) {
    if (signals[i].unit != joint_units[i]) {
      return "signal " + std::to_string(i + 1) + " '" + signals[i].name + "' is in '" +
             signals[i].unit + "', expected '" + joint_units[i] + "' (joint " +
             std::to_string(i + 1) + " of " + server + ")";
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_probes(const std::vector<std::string>& wanted,
                                        const std::vector<std::string>& offered,
                                        const std::string& server) {
  for (const auto& p : wanted) {
    if (std::find(offered.begin(), offered.end(), p) == offered.end()) {
      return "probe '" + p + "' is not served by " + server + ", expected one of: " + list(offered);
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_contacts(const std::vector<std::string>& wanted,
                                          const std::vector<std::string>& offered, const std::string& server) {
  std::set<std::string> seen;
  for (const auto& c : wanted) {
    if (!seen.insert(c).second) return "contact pair '" + c + "' is asked for twice";
    if (std::find(offered.begin(), offered.end(), c) == offered.end()) {
      return "contact pair '" + c + "' is not declared by " + server + ", expected one of: " + list(offered);
    }
  }
  return std::nullopt;
}

std::string server_name(const std::string& software) {
  return software.empty() ? std::string("the server") : "'" + software + "'";
}

}  // namespace

bool tokens_equal(const std::string& a, const std::string& b) {
  // Length is not secret; the content comparison touches every byte.
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = static_cast<unsigned char>(diff | (static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i])));
  }
  return diff == 0;
}

std::optional<std::string> check_hello(const Hello& hello, const ServerOffer& offer) {
  if (!offer.token.empty() && !tokens_equal(hello.token, offer.token)) {
    return hello.token.empty()
               ? std::string("the server requires a token, expected one in HELLO (--token or $BONDSIM_TOKEN)")
               : std::string("the token does not match the server's, expected the token the server was given");
  }
  const std::string server = server_name(offer.software);
  if (auto e = check_signal_names(hello.signals)) return e;
  if (auto e = check_units(hello.signals, offer.joint_units, server)) return e;
  if (auto e = check_probes(hello.probes, offer.probes, server)) return e;
  return check_contacts(hello.contacts, offer.contacts, server);
}

std::optional<std::string> check_welcome(const Welcome& welcome, const Hello& sent) {
  const std::string server = server_name(welcome.software);
  if (auto e = check_units(sent.signals, welcome.joint_units, server)) return e;
  if (auto e = check_probes(sent.probes, welcome.probes, server)) return e;
  if (welcome.contacts != sent.contacts) {
    return server + " grants the contact pairs " + list(welcome.contacts) + ", expected those asked for: " +
           list(sent.contacts);
  }
  return std::nullopt;
}

Welcome welcome_for(const ServerOffer& offer, const Hello& hello) {
  return Welcome{offer.joint_units, offer.probes, offer.software, hello.contacts};
}

std::vector<std::size_t> requested_pairs(const Hello& hello, const ServerOffer& offer) {
  std::vector<std::size_t> index;
  index.reserve(hello.contacts.size());
  for (const auto& c : hello.contacts) {
    const auto it = std::find(offer.contacts.begin(), offer.contacts.end(), c);
    index.push_back(static_cast<std::size_t>(it - offer.contacts.begin()));
  }
  return index;
}

}  // namespace bondsim::ipc
