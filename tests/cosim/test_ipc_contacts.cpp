// `receive contact NAME;` in the dynamics: the layout asks for the pairs in HELLO, and
// every exchange writes the first four points of each pair and the point count into the
// pair's received signals, against an in-process server playing the visualizer over
// TCP (values dyadic, so compared exactly).
#include <gtest/gtest.h>

#include <cmath>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/contact_signals.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/sinks/ipc_exchange.h"
#include "bondsim/sinks/ipc_layout.h"
#include "ipc/session/server.h"

namespace bs = bondsim::sinks;
namespace ipc = bondsim::ipc;

namespace {

bondsim::dae::IndexOneDae load(const std::string& name) {
  const auto m = bondsim::graph::load_model(std::string(BONDSIM_SOURCE_DIR) + "/tests/cosim/models/" + name, {});
  return bondsim::dae::analyse(m.system);
}

// What the fake scene reports for pair `index` at sent value x (mm): index + 1 points,
// the first at distance 100 - x, A at (x, index, 0), B at (100, index, 0), normal +x.
ipc::PairContacts fake_pair(double x, std::size_t index) {
  ipc::PairContacts pair;
  for (std::size_t k = 0; k <= index; ++k) {
    const double d = 100.0 - x + static_cast<double>(k);
    pair.push_back({d, {x, static_cast<double>(index), 0.0}, {100.0, static_cast<double>(index), 0.0}, {1.0, 0.0, 0.0}});
  }
  return pair;
}

// Signal k of the pair: point 1's ten fields, the count, then points 2 to 4 (NaN beyond
// the pair's points), written out here as the list of contact_signals.h reads.
double field(const ipc::PairContacts& pair, std::size_t k) {
  if (k == 10) return static_cast<double>(pair.size());
  const std::size_t point = k < 10 ? 0 : 1 + (k - 11) / 10, f = k < 10 ? k : (k - 11) % 10;
  if (point >= pair.size()) return std::nan("");
  const ipc::ContactPoint& c = pair[point];
  const double v[] = {c.distance, c.on_a.x, c.on_a.y,   c.on_a.z,   c.on_b.x,
                      c.on_b.y,   c.on_b.z, c.normal.x, c.normal.y, c.normal.z};
  return v[f];
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::unique_ptr<ipc::Server> fake_visualizer(std::vector<std::string> contacts) {
  ipc::ServerOptions o;
  o.offer = {{"mm"}, {"Tip"}, "", "fake scene", std::move(contacts)};
  o.report = [](const std::string&) {};
  auto server = ipc::Server::on_tcp("0", o);
  server->start([](const ipc::State& s, std::span<const std::size_t> pairs) {
    ipc::ProbeReply r{s.seq, s.t, {{s.values[0] + 0.5, 0.0, 0.0}}};
    for (std::size_t p : pairs) r.contacts.push_back(fake_pair(s.values[0], p));
    return r;
  });
  return server;
}

bs::IpcExchangeSettings settings_for(const ipc::Server& server) {
  bs::IpcExchangeSettings s;
  s.endpoint = ipc::parse_endpoint("127.0.0.1:" + std::to_string(server.port()));
  s.report = [](const std::string&) {};
  return s;
}

}  // namespace

TEST(CosimIpcContacts, LayoutAsksForThePairsAndMapsTheirSignals) {
  const auto model = load("contact_ipc.bgm");
  const bs::IpcLayout l = bs::ipc_layout(model);
  EXPECT_EQ(l.contacts, (std::vector<std::string>{"Wall", "Tip"}));
  EXPECT_EQ(l.probes, std::vector<std::string>{"Tip"});
  ASSERT_EQ(l.receives.size(), 1u + 2u * bondsim::dae::kContactSignalSuffixes.size());
  EXPECT_FALSE(l.receives[0].contact);
  EXPECT_EQ(model.inputs[l.receives[0].input].name, "Tip_x_mm");
  for (std::size_t i = 1; i < l.receives.size(); ++i) {
    constexpr std::size_t n = bondsim::dae::kContactSignalSuffixes.size();
    const std::size_t pair = (i - 1) / n, k = (i - 1) % n;
    EXPECT_TRUE(l.receives[i].contact);
    EXPECT_EQ(l.receives[i].probe, pair);
    EXPECT_EQ(l.receives[i].axis, static_cast<int>(k));
    EXPECT_EQ(model.inputs[l.receives[i].input].name,
              l.contacts[pair] + std::string(bondsim::dae::kContactSignalSuffixes[k]));
  }
}

TEST(CosimIpcContacts, EveryExchangeWritesTheFirstPointAndTheCount) {
  const auto model = load("contact_ipc.bgm");
  // The offer's order differs from the model's: Wall is pair 2 of the scene, Tip pair 0.
  auto server = fake_visualizer({"Tip", "Other", "Wall"});
  bs::IpcExchange ex(model, settings_for(*server));
  const bs::IpcLayout& l = ex.layout();
  std::vector<double> inputs(model.inputs.size(), 0.0);
  for (int step = 1; step <= 5; ++step) {
    const double x = 8.25 * step;
    const double sends[] = {x};
    ex.exchange(0.001 * step, sends, inputs);
    const double* v = ex.values_of(ex.last_seq());
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v[0], x + 0.5) << "the probe coordinate";
    for (std::size_t i = 1; i < l.receives.size(); ++i) {
      const std::size_t scene_pair = l.receives[i].probe == 0 ? 2 : 0;  // Wall, Tip
      const double expected = field(fake_pair(x, scene_pair), static_cast<std::size_t>(l.receives[i].axis));
      EXPECT_TRUE(same(v[i], expected)) << model.inputs[l.receives[i].input].name << " at step " << step;
      EXPECT_TRUE(same(inputs[l.receives[i].input], expected)) << "the model's input holds the received value";
    }
  }
  // Wall has a manifold of 3 points, Tip the nearest point only: Wall's third point is
  // its signals 31 to 40, its fourth NaN; Tip's second NaN.
  const double* last = ex.values_of(ex.last_seq());
  EXPECT_EQ(last[1 + 10], 3.0);
  EXPECT_EQ(last[1 + 21], 100.0 - 8.25 * 5 + 2.0) << "Wall_3_d_mm";
  EXPECT_TRUE(std::isnan(last[1 + 31])) << "Wall_4_d_mm";
  EXPECT_EQ(last[1 + 41 + 10], 1.0);
  EXPECT_TRUE(std::isnan(last[1 + 41 + 11])) << "Tip_2_d_mm";
  ex.finish();
  EXPECT_FALSE(ex.lost()) << ex.loss_message();
  const auto end = server->wait_for(std::chrono::seconds(10));
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, ipc::SessionEnd::Bye) << end->message;
}

TEST(CosimIpcContacts, AScenewithoutThePairRejectsTheRunByName) {
  const auto model = load("contact_ipc.bgm");
  auto server = fake_visualizer({"Tip"});
  try {
    bs::IpcExchange ex(model, settings_for(*server));
    FAIL() << "expected a rejection";
  } catch (const ipc::Error& e) {
    EXPECT_EQ(e.kind(), ipc::Error::Kind::Rejected);
    EXPECT_NE(std::string(e.what()).find("contact pair 'Wall' is not declared by 'fake scene', expected one of: Tip"),
              std::string::npos)
        << e.what();
  }
}
