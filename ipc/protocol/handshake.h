#pragma once
// The handshake's rules, as pure functions so both sides apply the same ones and tests
// can check every mismatch without a transport.  A mismatch is the text of the REJECT
// (server side) or ERROR (client side) and of the exception both programs report.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ipc/protocol/messages.h"

namespace bondsim::ipc {

// What a server serves: one unit per joint ("rad" for a revolute joint, "mm" for a
// prismatic one), its probes in reply order, and the token it requires ("" = none).
struct ServerOffer {
  std::vector<std::string> joint_units;
  std::vector<std::string> probes;
  std::string token;
  std::string software;
  // The contact pairs a client may ask for (the scene's Contact statements), by name.
  std::vector<std::string> contacts{};
};

// nullopt if the server accepts the HELLO, else the reason for the REJECT.
std::optional<std::string> check_hello(const Hello& hello, const ServerOffer& offer);

// nullopt if the WELCOME fits what the client announced in `sent`, else the reason.
std::optional<std::string> check_welcome(const Welcome& welcome, const Hello& sent);

// The WELCOME a server sends for an accepted HELLO: it grants the HELLO's contact pairs.
Welcome welcome_for(const ServerOffer& offer, const Hello& hello = {});

// For an accepted HELLO: the index in offer.contacts of each pair it asks for, in its order.
std::vector<std::size_t> requested_pairs(const Hello& hello, const ServerOffer& offer);

// Equal tokens, compared in time independent of where they differ.
bool tokens_equal(const std::string& a, const std::string& b);

}  // namespace bondsim::ipc
