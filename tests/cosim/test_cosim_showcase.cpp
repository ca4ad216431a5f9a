// The showcase, end to end with the real programs: models/abb_irb1600_push.bgm (the
// IRB 1600 on Eq. 3 sweeping its forearm through a free box on a table) co-simulated
// with `bondsim-visual serve` of scripts/abb_irb1600_push.scn, over its first 0.5 s
// (the forearm strikes the box at 0.154 s and pushes it again from 0.31 s to 0.40 s).  Each check
// against a computation of its own from the CSV columns: the box's momentum against
// the integral of the contact forces plus gravity, its energy against the work of the
// forearm and of the table, friction's power, and that the forearm did push it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;

namespace {

const std::string kModel = ct::project_path("models/abb_irb1600_push.bgm");
const std::string kScript = ct::project_path("scripts/abb_irb1600_push.scn");
constexpr double kBoxMass = 2.0;  // kg, the model's m_box
constexpr double kGravity = 9.81;

using bondsim::plot::CsvTable;

const std::vector<double>& col(const CsvTable& t, const std::string& name) { return t.columns[ct::column(t, name)]; }

// The forearm reaches the box only after sweeping towards it, then pushes it along the
// table: the box slides and turns, stays on the table and never meets the floor.
void the_forearm_pushes_the_box_across_the_table(const CsvTable& table) {
  const auto& t = col(table, "t_s");
  const auto& push = col(table, "push_normal_N");
  const auto& floor = col(table, "floor_normal_N");
  const auto& x = col(table, "box_x_mm");
  const auto& y = col(table, "box_y_mm");
  const auto& z = col(table, "box_z_mm");
  const auto& yaw = col(table, "box_yaw_rad");
  std::size_t first = t.size();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (push[i] > 0.0) {
      first = i;
      break;
    }
  ASSERT_LT(first, t.size()) << "the forearm never touched the box";
  // At t = 0 the forearm is 72 mm from the box's face (`bondsim-visual contacts`).
  // Measured: first force at 0.1544 s.
  EXPECT_GT(t[first], 0.1);
  EXPECT_LT(t[first], 0.2);
  double most_push = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    most_push = std::max(most_push, push[i]);
    EXPECT_EQ(floor[i], 0.0) << "row " << i;
    // Resting, the centre is 80 mm above the table's top face (880 mm); the box tips on an
    // edge when first struck (measured up to 3.9 mm higher).
    EXPECT_NEAR(z[i], 960.0, 10.0) << "row " << i;
  }
  const double moved = std::hypot(x.back() - x.front(), y.back() - y.front());
  std::printf("showcase: first push at %.4f s, largest push %.1f N, box moved %.1f mm, turned %.4f rad\n", t[first],
              most_push, moved, yaw.back() - yaw.front());
  // Measured 169.7 mm by 0.5 s (the forearm passes at about 0.4 m/s), mostly along -y,
  // and turned by 0.16 rad.
  EXPECT_GT(moved, 100.0);
  EXPECT_LT(y.back(), y.front() - 100.0);
  EXPECT_GT(std::fabs(yaw.back() - yaw.front()), 0.05);
}

// m (v(t) - v(0)) against the model's integral of the three contacts' forces on the box
// (impulse_*_Ns, a state of its own, from the contact components' force signals) plus
// m g t.  A sign or a routing error between a contact component and the box (the
// BodyManifoldContact's side B, the junctions at the box's centre) shows here.
void momentum_is_the_impulse_of_the_contacts_and_gravity(const CsvTable& table) {
  const auto& t = col(table, "t_s");
  double worst = 0.0, largest = 0.0;
  for (const char* axis : {"x", "y", "z"}) {
    const auto& v = col(table, std::string("box_v") + axis + "_mps");
    const auto& impulse = col(table, std::string("impulse_") + axis + "_Ns");
    const double g = std::string(axis) == "z" ? -kGravity : 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double change = kBoxMass * (v[i] - v[0]);
      largest = std::max(largest, std::fabs(change));
      worst = std::max(worst, std::fabs(change - impulse[i] - kBoxMass * g * (t[i] - t[0])));
    }
  }
  std::printf("showcase: momentum change up to %.3f N s, balance within %.3e N s\n", largest, worst);
  // Measured 6.4e-8 N s against a change of 1.21 N s (rtol 1e-8, states of order 1).
  EXPECT_GT(largest, 0.5);
  EXPECT_LT(worst, 1e-5);
}

// The box's energy (kinetic + potential) changes by the work of the forearm's force on
// it plus the work of the table's and floor's forces (push_work_J, ground_work_J: the
// integrals of each force's power at the box's points).  The table and the floor never
// give the box energy: their work is at most what their springs held at the start
// (the box rests on four sunk corners), less what they hold now.
void the_table_never_gives_the_box_energy(const CsvTable& table) {
  const auto& energy = col(table, "box_energy_J");
  const auto& push_work = col(table, "push_work_J");
  const auto& ground_work = col(table, "ground_work_J");
  const auto& elastic = col(table, "ground_elastic_J");
  double balance = 0.0, created = -1.0;
  for (std::size_t i = 0; i < energy.size(); ++i) {
    balance = std::max(balance, std::fabs(energy[i] - energy[0] - push_work[i] - ground_work[i]));
    created = std::max(created, ground_work[i] + elastic[i] - elastic[0]);
  }
  std::printf("showcase: work of the forearm %.4f J, of the table %.4f J; balance within %.3e J, table's gain %.3e J\n",
              push_work.back(), ground_work.back(), balance, created);
  // Measured: the forearm does 1.01 J, the table takes 0.91 J back (friction, damping).
  EXPECT_GT(push_work.back(), 0.5);
  EXPECT_LT(ground_work.back(), -0.5);
  // Measured 9.6e-8 J, as the momentum balance.
  EXPECT_LT(balance, 1e-5);
  // Measured 3.1e-13 J: the table's damping and friction only take energy out.  1e-8 J is
  // 1e-8 of the forearm's work.
  EXPECT_LT(created, 1e-8);
}

// Friction's power at every tracked point of the three pairs (the largest, each row) is
// <= 0: it opposes the slip, and a point's normal force is never a pull.  A slot whose
// mode the restart after an exchange at an event kept while the exchange gave it another
// point would pull until the next exchange and fail this (docs/contact.md, the
// showcase); the model's rows are never at an exchange instant, where a row mixes the
// answer's points with the modes from before the restart.
void friction_opposes_slip(const CsvTable& table) {
  const auto& power = col(table, "friction_power_W");
  const auto& push = col(table, "push_normal_N");
  const auto& table_normal = col(table, "table_normal_N");
  std::size_t pushing = 0;
  for (std::size_t i = 0; i < power.size(); ++i) {
    EXPECT_LE(power[i], 0.0) << "row " << i;
    EXPECT_GE(push[i], 0.0) << "row " << i;
    EXPECT_GE(table_normal[i], 0.0) << "row " << i;
    if (push[i] > 0.0) ++pushing;
  }
  std::printf("showcase: the forearm pushes on %zu of %zu rows\n", pushing, power.size());
  // Not vacuous: measured 68 rows with the forearm pushing (in two bouts).
  EXPECT_GE(pushing, 30u);
}

}  // namespace

// One run of 0.5 s (a single process, so the four checks share it), the model's rows
// (every 0.977 ms).
TEST(CosimShowcase, PushesTheBoxWithMomentumEnergyAndFrictionConsistent) {
  ct::TempDir d;
  // Fresh KLU pivots at every setup, as .ci/main-job runs it (docs/contact.md, "Limits
  // in the solver").
  auto p = ct::start_bondsim(d, "showcase",
                             {"run", kModel, "--with-visual", kScript, "--t-end", "0.5", "--klu-pivots", "every",
                              "--out", d / "push.csv"});
  ASSERT_EQ(p->exit_code(), 0) << p->err();
  const CsvTable table = bondsim::plot::read_csv(d / "push.csv");
  // 512 rows on the grid and the last at t_end.
  ASSERT_EQ(table.rows(), 513u);
  ASSERT_EQ(col(table, "t_s").back(), 0.5);
  {
    SCOPED_TRACE("the forearm pushes the box across the table");
    the_forearm_pushes_the_box_across_the_table(table);
  }
  {
    SCOPED_TRACE("momentum is the impulse of the contacts and gravity");
    momentum_is_the_impulse_of_the_contacts_and_gravity(table);
  }
  {
    SCOPED_TRACE("the table never gives the box energy");
    the_table_never_gives_the_box_energy(table);
  }
  {
    SCOPED_TRACE("friction opposes slip");
    friction_opposes_slip(table);
  }
}
