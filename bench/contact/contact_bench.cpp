// The contact query's time per pair (geometry::query_contacts, what SceneContacts runs
// for each Contact at each exchange), against the same run's baseline: FCL's bare
// distance call on the same geometry at the same poses, which is the least any query
// of the pair must spend.  Primitive pairs (targets: <= 5 us per pair) and the
// IRB 1600 CAD meshes of ../shared/meshes/abb_irb1600_6_12/ (metres, scaled to mm)
// against a box (target: <= 50 us per pair); the CAD part is skipped, saying so, when
// the folder is absent.
//
// Each case sweeps 1000 poses (a box or body moving through separated, touching and
// penetrating placements) `--reps` times per round; the medians are over `--rounds`
// rounds of the per-query mean, in the thread's CPU time.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <fcl/narrowphase/distance.h>

#include "geometry/collision/convex_penetration.h"
#include "geometry/collision/fcl_shape.h"
#include "geometry/collision/pair_query.h"
#include "geometry/meshfile/read_mesh.h"

namespace bg = bondsim::geometry;
namespace fs = std::filesystem;
using Eigen::Isometry3d;
using Eigen::Vector3d;

namespace {

bg::FclShape shape(bg::ShapeGeometry g, const Isometry3d& local = Isometry3d::Identity()) {
  bg::CollisionShape s;
  s.geometry = std::move(g);
  s.local = local;
  s.source = "bench";
  return bg::make_fcl_shape(s);
}

Isometry3d pose(const Vector3d& t, double angle, const Vector3d& axis) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

struct Case {
  std::string name;
  bg::FclShape a, b;
  std::vector<Isometry3d> poses_a;  // B stays at the identity
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The CPU time of this thread, in microseconds: on a machine shared with other jobs the
// wall time counts the time the thread waits for a core, this does not.
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

// Mean CPU microseconds per call of `f(pose)` over the poses, `reps` sweeps.
double time_per_call(const std::vector<Isometry3d>& poses, int reps,
                     const std::function<double(const Isometry3d&)>& f, double& sink) {
  const double t0 = thread_cpu_us();
  for (int r = 0; r < reps; ++r)
    for (const auto& p : poses) sink += f(p);
  const double t1 = thread_cpu_us();
  return (t1 - t0) / static_cast<double>(reps * static_cast<int>(poses.size()));
}

void run_case(const Case& c, int rounds, int reps) {
  double sink = 0;
  const fcl::DistanceRequestd req(true, false, 0, 0, bg::kDistanceTolerance, fcl::GST_INDEP);
  auto bare = [&](const Isometry3d& p) {
    fcl::DistanceResultd res;
    const fcl::Transform3d ta(p * c.a.local), tb(c.b.local);
    return fcl::distance(c.a.geometry.get(), ta, c.b.geometry.get(), tb, req, res);
  };
  // The bodies as SceneContacts holds them: built once, not copied per query.
  const std::vector<bg::FclShape> body_a{c.a}, body_b{c.b};
  auto query = [&](const Isometry3d& p) {
    return bg::query_contacts(body_a, p, body_b, Isometry3d::Identity(), 0).front().distance;
  };
  // The support-function contact alone (convex_penetration.h), for the primitive pairs
  // that take it: the part of the query that replaces FCL's EPA.
  const bool primitives = !c.a.is_mesh && !c.b.is_mesh;
  auto support = [&](const Isometry3d& p) {
    return bg::convex_contact(c.a.exact, p * c.a.local, c.b.exact, c.b.local).distance;
  };
  std::vector<double> base_us, query_us, support_us;
  for (int r = 0; r < rounds; ++r) {
    base_us.push_back(time_per_call(c.poses_a, reps, bare, sink));
    query_us.push_back(time_per_call(c.poses_a, reps, query, sink));
    if (primitives) support_us.push_back(time_per_call(c.poses_a, reps, support, sink));
  }
  int penetrating = 0;
  for (const auto& p : c.poses_a)
    if (bg::query_contacts(body_a, p, body_b, Isometry3d::Identity(), 0).front().distance <= 0) ++penetrating;
  const double q = median(query_us), b = median(base_us);
  char extra[64] = "";
  if (primitives) std::snprintf(extra, sizeof extra, "  support functions alone %6.2f us", median(support_us));
  std::printf("%-58s %6zu poses (%4d penetrating)  query %8.2f us  bare FCL distance %8.2f us  ratio %5.2f%s%s\n",
              c.name.c_str(), c.poses_a.size(), penetrating, q, b, q / b, extra, sink == 0.123 ? " " : "");
}

// 1000 poses of A descending through the top face z = 0 of B: from `high` above to
// `low` (negative: into it), turning about a tilted axis on the way.
std::vector<Isometry3d> sweep(double high, double low, const Vector3d& centre) {
  std::vector<Isometry3d> poses;
  for (int i = 0; i < 1000; ++i) {
    const double s = i / 999.0;
    poses.push_back(pose(centre + Vector3d(0, 0, high + (low - high) * s), 0.7 * s,
                         Vector3d(0.3, 0.5, 1.0)));
  }
  return poses;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"contact query time per pair (geometry/collision) against bare FCL distance"};
  int rounds = 7, reps = 20;
  std::string shared = "";
  app.add_option("--rounds", rounds, "rounds (the median is taken over them)")->check(CLI::PositiveNumber);
  app.add_option("--reps", reps, "sweeps of the 1000 poses per round")->check(CLI::PositiveNumber);
  std::string only;
  app.add_option("--only", only, "run only the cases whose name contains this text (for profiling one pair)");
  app.add_option("--meshes", shared, "the IRB 1600 mesh folder (default ../shared/meshes/abb_irb1600_6_12 beside the source tree)");
  CLI11_PARSE(app, argc, argv);
  if (shared.empty()) shared = std::string(BONDSIM_SOURCE_DIR) + "/../shared/meshes/abb_irb1600_6_12";

  // The ground: a 1000 x 1000 x 100 box whose top face is z = 0.
  const auto ground = shape(bg::BoxShape{Vector3d(1000, 1000, 100)},
                            pose(Vector3d(0, 0, -50), 0, Vector3d::UnitZ()));
  std::vector<Case> cases;
  cases.push_back({"box 40x30x20 - box", shape(bg::BoxShape{Vector3d(40, 30, 20)}), ground, sweep(30, -2, Vector3d::Zero())});
  cases.push_back({"sphere r10 - box", shape(bg::SphereShape{10}), ground, sweep(30, -2, Vector3d::Zero())});
  cases.push_back({"cylinder r10.84 l1000 - box", shape(bg::CylinderShape{10.84, 1000}), ground,
                   sweep(500, 420, Vector3d::Zero())});
  cases.push_back({"cone r10 l30 - box", shape(bg::ConeShape{10, 30}), ground, sweep(40, 10, Vector3d::Zero())});
  bg::ConvexShape frustum;  // a square frustum, base 16 x 16, top 8 x 8, height 12
  for (const double z : {-6.0, 6.0})
    for (const auto& [x, y] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}})
      frustum.vertices.emplace_back((z < 0 ? 8 : 4) * x, (z < 0 ? 8 : 4) * y, z);
  frustum.faces = {{3, 2, 1, 0}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  cases.push_back({"convex frustum 16/8 h12 - box", shape(frustum), ground, sweep(30, -2, Vector3d::Zero())});
  cases.push_back({"cylinder r10 l40 - cylinder r20 l80", shape(bg::CylinderShape{10, 40}),
                   shape(bg::CylinderShape{20, 80}, pose(Vector3d(0, 0, -20), std::numbers::pi / 2, Vector3d::UnitX())),
                   sweep(30, -2, Vector3d::Zero())});

  std::printf("primitive pairs (target <= 5 us per pair)\n");
  auto selected = [&](const std::string& name) { return name.find(only) != std::string::npos; };
  for (const auto& c : cases)
    if (selected(c.name)) run_case(c, rounds, reps);

  std::printf("IRB 1600 CAD meshes against the ground box (target <= 50 us per pair)\n");
  if (!fs::is_directory(shared)) {
    std::printf("  skipped: %s not found\n", shared.c_str());
    return 0;
  }
  // A link in mm, and its bounding box.
  auto read_link = [&](const char* link, Vector3d& lo, Vector3d& hi) {
    const fs::path file = fs::path(shared) / (std::string(link) + ".stl");
    auto soup = std::make_shared<bg::TriangleSoup>(bg::read_mesh(file));
    lo = Vector3d::Constant(1e300);
    hi = Vector3d::Constant(-1e300);
    for (auto& p : soup->positions) {
      p *= 1000.0;  // metres -> mm
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return soup;
  };
  for (const char* link : {"base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6"}) {
    if (!selected(link)) continue;
    Vector3d lo, hi;
    auto soup = read_link(link, lo, hi);
    const std::size_t triangles = soup->triangles.size();
    const auto mesh = shape(bg::MeshShape{soup});
    // Two sweeps of the link turning as it descends: lowered by its bounding box's
    // lowest point (from 30 mm above the ground to 2 mm into it unturned; turned, the
    // far parts swing up to 83 mm into the box, and every triangle in it is a
    // contact), and lowered by its true lowest point at each pose, 30 mm above the
    // ground to 2 mm into it (the contacts a resting or landing link has).
    const Vector3d centre(-0.5 * (lo.x() + hi.x()), -0.5 * (lo.y() + hi.y()), -lo.z());
    const std::vector<Isometry3d> deep = sweep(30, -2, centre);
    std::vector<Isometry3d> surface = deep;
    double deepest = 0;
    for (std::size_t i = 0; i < deep.size(); ++i) {
      double lowest = 1e300;
      for (const auto& p : soup->positions) lowest = std::min(lowest, (deep[i] * p).z());
      deepest = std::max(deepest, -lowest);
      const double target = 30 + (-2 - 30) * static_cast<double>(i) / static_cast<double>(deep.size() - 1);
      surface[i].translation().z() += target - lowest;
    }
    const std::string name = std::string(link) + " (" + std::to_string(triangles) + " triangles) - box";
    char depth[48];
    std::snprintf(depth, sizeof depth, ", down to %.0f mm in", deepest);
    run_case({name + depth, mesh, ground, deep}, rounds, std::max(1, reps / 4));
    run_case({name + ", lowest point 30..-2 mm", mesh, ground, surface}, rounds, std::max(1, reps / 4));
  }

  // The other mesh pairs go through FCL's own mesh queries (pair_query.h): link_6 (the
  // flange, 1260 triangles) lowered by its bounding box's lowest point from 30 mm above
  // the top (z = 0) of a sphere r 500, a cylinder r 50 l 100 and a cone r 50 l 100 (axis
  // z, apex up), and of link_5 (1096 triangles, its top there), to 20 mm below it,
  // turning as above.
  std::printf("IRB 1600 link_6 against other shapes (FCL's mesh queries; target <= 50 us per pair)\n");
  const char* flange = "link_6";
  Vector3d lo6, hi6, lo5, hi5;
  const auto link6 = shape(bg::MeshShape{read_link(flange, lo6, hi6)});
  const Vector3d centre6(-0.5 * (lo6.x() + hi6.x()), -0.5 * (lo6.y() + hi6.y()), -lo6.z());
  auto soup5 = read_link("link_5", lo5, hi5);
  const auto link5 = shape(bg::MeshShape{soup5}, pose(Vector3d(-0.5 * (lo5.x() + hi5.x()), -0.5 * (lo5.y() + hi5.y()), -hi5.z()),
                                                     0, Vector3d::UnitZ()));
  const std::vector<Case> others{
      {"link_6 - sphere r500", link6, shape(bg::SphereShape{500}, pose(Vector3d(0, 0, -500), 0, Vector3d::UnitZ())),
       sweep(30, -20, centre6)},
      {"link_6 - cylinder r50 l100", link6,
       shape(bg::CylinderShape{50, 100}, pose(Vector3d(0, 0, -50), 0, Vector3d::UnitZ())), sweep(30, -20, centre6)},
      {"link_6 - cone r50 l100", link6, shape(bg::ConeShape{50, 100}, pose(Vector3d(0, 0, -50), 0, Vector3d::UnitZ())),
       sweep(30, -20, centre6)},
      {"link_6 - link_5 (mesh - mesh)", link6, link5, sweep(30, -20, centre6)},
  };
  for (const auto& c : others)
    if (selected(c.name)) run_case(c, rounds, std::max(1, reps / 4));
  return 0;
}
