#include "visual/script/build_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "visual/mesh/mesh_ops.h"
#include "visual/mesh/part_loader.h"
#include "visual/mesh/part_search.h"
#include "visual/mesh/primitives.h"
#include "geometry/meshfile/triangle_soup.h"
#include "geometry/topology/mesh_topology.h"
#include "visual/script/collision_shapes.h"
#include "visual/script/keywords.h"
#include "visual/script/transform.h"

namespace bondsim::visual {

namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

// "did you mean 'Base'?" when a known name differs only in case or by a typo or two.
std::vector<std::string> suggestion(const std::string& wrong, const std::vector<std::string>& known) {
  const std::string* best = nullptr;
  std::size_t best_d = 3;
  for (const auto& k : known) {
    const std::size_t d = to_lower(k) == to_lower(wrong) ? 0 : edit_distance(k, wrong);
    // A one-letter name is one edit from every other: only suggest real near misses.
    if (d < best_d && d < wrong.size()) {
      best_d = d;
      best = &k;
    }
  }
  if (!best) return {};
  return {"did you mean '" + *best + "'?"};
}

struct Item {
  std::string kind;  // "cube", "part", "set", ... for messages
  SourceLoc loc;
  std::vector<Mesh> meshes;  // in the item's own frame
  std::vector<geometry::CollisionShape> shapes;  // the same, as exact collision geometry
  // For a set: the sets it holds (directly or through other sets), each with the
  // indices of its shapes in `shapes`, so that a Contact can name a set.
  std::map<std::string, std::vector<std::size_t>> nested;
  bool used = false;
};

// Where a set's shapes went: the body and the indices in its collision list.
struct Placement {
  int body = 0;
  std::vector<std::size_t> shapes;
};

std::vector<std::size_t> index_range(std::size_t from, std::size_t count) {
  std::vector<std::size_t> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = from + i;
  return out;
}

void append_shifted(std::vector<std::size_t>& dst, const std::vector<std::size_t>& src,
                    std::size_t offset) {
  for (std::size_t i : src) dst.push_back(i + offset);
}

class Builder {
 public:
  Builder(const ast::Script& script, const BuildOptions& options)
      : script_(script), options_(options) {}

  Scene run() {
    system();
    for (const auto& statement : script_.statements)
      std::visit([this](const auto& s) { statement_(s); }, statement);
    // A Contact's sides are resolved once every Set has added its shapes.
    for (const auto* c : contacts_) contact(*c);
    warnings();
    return std::move(scene_);
  }

 private:
  void system() {
    const ast::SystemDecl& sys = script_.system;
    scene_.system_name = sys.name;
    scene_.source_file = script_.file;
    scene_.system = evaluate_transform(sys.transform);
    std::size_t independent = 0;  // the next value of the `initial` and `maximum` lists
    for (std::size_t k = 0; k < sys.joints.size(); ++k) {
      const ast::JointDecl& jd = sys.joints[k];
      Joint j;
      j.index = jd.index;
      j.parent = jd.parent;
      j.offset = evaluate_transform(jd.offset);
      j.type = jd.type;
      j.axis = Eigen::Vector3d::Unit(jd.axis);
      const auto unit_of = [](JointType t) { return t == JointType::Revolute ? kDeg : 1.0; };
      const double unit = unit_of(j.type);
      if (jd.follows == 0) {
        if (!sys.initial.empty()) j.initial = sys.initial[independent].value * unit;
        if (!sys.maximum.empty()) j.limit = sys.maximum[independent].value * unit;
        ++independent;
      } else {
        // The parser checked that the leader is earlier and independent.
        const Joint& leader = scene_.joints[static_cast<std::size_t>(jd.follows) - 1];
        j.follows = jd.follows;
        j.times = jd.times * unit / unit_of(leader.type);
        j.plus = jd.plus * unit;
        if (!std::isfinite(j.times))
          throw SourceError(jd.times_loc, "factor " + shown(jd.times) +
                                              " after 'times', expected a factor whose value in "
                                              "mm per rad is finite");
        j.initial = j.times * leader.initial + j.plus;
      }
      scene_.joints.push_back(j);
    }
    for (std::size_t k = 0; k <= sys.joints.size(); ++k) {
      Body b;
      b.index = static_cast<int>(k);
      b.name = body_name(b.index);
      scene_.bodies.push_back(std::move(b));
    }
    first_use_.assign(scene_.bodies.size(), SourceLoc{});
    render_loc_.assign(scene_.bodies.size(), SourceLoc{});
  }

  std::string body_name(int k) const {
    return k == 0 ? scene_.system_name : scene_.system_name + "#" + std::to_string(k);
  }
  std::string body_range() const {
    const int n = static_cast<int>(scene_.joints.size());
    if (n == 0) return scene_.system_name + " (the system has no joints)";
    return scene_.system_name + " or " + body_name(1) + (n > 1 ? " .. " + body_name(n) : "") +
           " (the system has " + std::to_string(n) + (n == 1 ? " joint)" : " joints)");
  }

  std::vector<std::string> known_names() const {
    std::vector<std::string> names{scene_.system_name};
    for (const auto& [name, item] : items_) names.push_back(name);
    return names;
  }

  void declare(const std::string& name, const SourceLoc& loc, Item item) {
    if (name == scene_.system_name)
      throw SourceError(loc, "'" + name + "', the system's name, expected a name of its own for the " +
                                 item.kind);
    if (const auto it = items_.find(name); it != items_.end())
      throw SourceError(loc, "second declaration of '" + name + "' (a " + it->second.kind +
                                 " at " + format_line_column(it->second.loc) + "), expected a new name");
    item.loc = loc;
    items_.emplace(name, std::move(item));
  }

  // A name that must be a body: SYSTEM, SYSTEM#k.
  int body(const ast::NameRef& ref) const {
    if (ref.name == scene_.system_name) {
      const int k = ref.body_index.value_or(0);
      if (k > static_cast<int>(scene_.joints.size()))
        throw SourceError(ref.loc, "body '" + ref.text + "' beyond the joints, expected " + body_range());
      return k;
    }
    if (!ref.body_index) {
      if (const auto it = items_.find(ref.name); it != items_.end())
        throw SourceError(ref.loc, "'" + ref.text + "', a " + it->second.kind + ", expected a body: " +
                                       body_range());
    }
    throw SourceError(ref.loc, "unknown body '" + ref.text + "', expected a body: " + body_range(),
                      suggestion(ref.name, {scene_.system_name}));
  }

  // A name that must be a shape, part or set.
  Item& item(const ast::NameRef& ref) {
    if (ref.name == scene_.system_name)
      throw SourceError(ref.loc, "'" + ref.text + "', a body, expected a shape, part or set to add");
    const auto it = items_.find(ref.name);
    if (ref.body_index || it == items_.end())
      throw SourceError(ref.loc, "unknown name '" + ref.text +
                                     "', expected a shape, part or set declared above",
                        ref.body_index ? std::vector<std::string>{} : suggestion(ref.name, known_names()));
    return it->second;
  }

  void statement_(const ast::ShapeDecl& s) {
    Item it;
    it.kind = to_lower(s.keyword);
    try {
      it.meshes.push_back(std::visit([](const auto& shape) { return make(shape); }, s.shape));
      it.shapes.push_back(
          std::visit([](const auto& shape) { return collision_shape(shape); }, s.shape));
      it.shapes.back().source = it.kind + " '" + s.name + "'";
    } catch (const std::invalid_argument& e) {
      throw SourceError(s.name_loc, std::string(e.what()) + " in " + it.kind + " '" + s.name +
                                        "', expected " +
                                        (it.kind == "prism" ? "a simple polygon (edges meeting only "
                                                              "at shared corners)"
                                                            : "faces with area"));
    }
    declare(s.name, s.name_loc, std::move(it));
  }

  static Mesh make(const ast::Cube& c) { return make_box(c.size); }
  static Mesh make(const ast::Cylinder& c) {
    return make_cylinder(c.diameter, c.length, c.resolution);
  }
  static Mesh make(const ast::Sphere& s) { return make_sphere(s.diameter, s.resolution); }
  static Mesh make(const ast::Cone& c) {
    return make_cone(c.diameter, c.top, c.length, c.resolution);
  }
  static Mesh make(const ast::Prism& p) { return make_prism(p.polygon, p.length); }
  static Mesh make(const ast::Module& m) { return make_module(m.vertices, m.faces); }

  const PartSearchPath& search_path() {
    if (!search_path_) {
      search_path_ = options_.env_parts
                         ? make_part_search_path(script_.file, options_.part_dirs, *options_.env_parts)
                         : make_part_search_path(script_.file, options_.part_dirs);
    }
    return *search_path_;
  }

  void statement_(const ast::PartDecl& p) {
    const auto file = find_part(search_path(), p.name);
    if (!file) {
      std::vector<std::string> notes;
      for (const auto& folder : search_path().folders) {
        std::error_code ec;
        notes.push_back("searched " + folder.string() +
                        (fs::is_directory(folder, ec) ? "" : " (no such folder)"));
      }
      throw SourceError(p.name_loc, "part '" + p.name + "' not found, expected " + p.name +
                                        ".stl (or " + p.name +
                                        ".EXT in another format assimp reads) in a folder of "
                                        "the part search path (--parts DIR, BONDSIM_PARTS)",
                        notes);
    }
    Item it;
    it.kind = "part";
    try {
      LoadedPart part = load_part(*file, p.scale);
      it.meshes.push_back(std::move(part.mesh));
      geometry::CollisionShape shape;
      shape.geometry = geometry::MeshShape{std::move(part.soup)};
      shape.source = "part '" + p.name + "'";
      it.shapes.push_back(std::move(shape));
    } catch (const geometry::MeshFileError& e) {
      // Keep the reader's "<found>, expected <what>", located at the Part statement.
      std::string reason = e.what();
      const std::string prefix = e.path() + ": error: ";
      if (reason.rfind(prefix, 0) == 0) reason = reason.substr(prefix.size());
      throw SourceError(p.name_loc, "part '" + p.name + "' in " + file->string() + ": " + reason);
    }
    scene_.parts.push_back({p.name, file->string(), p.scale, it.meshes.front().triangle_count()});
    declare(p.name, p.name_loc, std::move(it));
  }

  void statement_(const ast::SetDecl& s) {
    // Resolve and copy the items first: "Set A add A" is an unknown name for a new A.
    std::vector<Mesh> meshes;
    std::vector<geometry::CollisionShape> shapes;
    std::map<std::string, std::vector<std::size_t>> nested;
    for (const auto& si : s.items) {
      Item& it = item(si.ref);
      it.used = true;
      const Eigen::Isometry3d T = evaluate_transform(si.transform);
      for (const auto& m : it.meshes) meshes.push_back(transformed(m, T));
      const std::size_t offset = shapes.size();
      for (const auto& shape : it.shapes) {
        shapes.push_back(shape);
        shapes.back().local = T * shape.local;
      }
      if (it.kind == "set") {
        append_shifted(nested[si.ref.name], index_range(0, it.shapes.size()), offset);
        for (const auto& [name, indices] : it.nested) append_shifted(nested[name], indices, offset);
      }
    }
    const ast::NameRef& target = s.target;
    if (target.name == scene_.system_name || target.body_index) {
      const int k = body(target);
      if (first_use_[static_cast<std::size_t>(k)].line == 0)
        first_use_[static_cast<std::size_t>(k)] = target.loc;
      Body& b = scene_.bodies[static_cast<std::size_t>(k)];
      for (auto& m : meshes) b.meshes.push_back(std::move(m));
      const std::size_t offset = b.collision.size();
      for (auto& shape : shapes) b.collision.push_back(std::move(shape));
      for (const auto& [name, indices] : nested) {
        Placement placement{k, {}};
        append_shifted(placement.shapes, indices, offset);
        placements_[name].push_back(std::move(placement));
      }
      return;
    }
    if (const auto it = items_.find(target.name); it != items_.end()) {
      if (it->second.kind != "set")
        throw SourceError(target.loc, "'" + target.text + "', a " + it->second.kind + " (at " +
                                          format_line_column(it->second.loc) +
                                          "), expected a set name (new, or a set to add to)");
      Item& set = it->second;
      for (auto& m : meshes) set.meshes.push_back(std::move(m));
      const std::size_t offset = set.shapes.size();
      for (auto& shape : shapes) set.shapes.push_back(std::move(shape));
      for (const auto& [name, indices] : nested) append_shifted(set.nested[name], indices, offset);
      return;
    }
    Item set;
    set.kind = "set";
    set.meshes = std::move(meshes);
    set.shapes = std::move(shapes);
    set.nested = std::move(nested);
    declare(target.name, target.loc, std::move(set));
  }

  void statement_(const ast::RenderDecl& r) {
    const int k = body(r.body);
    Body& b = scene_.bodies[static_cast<std::size_t>(k)];
    b.rendered = true;
    render_loc_[static_cast<std::size_t>(k)] = r.body.loc;
    if (r.color) b.color = r.color->cwiseMax(0.0).cwiseMin(1.0).cast<float>();
  }

  void statement_(const ast::ProbeDecl& p) {
    for (const auto& q : scene_.probes)
      if (q.name == p.name)
        throw SourceError(p.name_loc, "second probe '" + p.name + "', expected a new probe name");
    Probe probe;
    probe.name = p.name;
    probe.body = body(p.body);
    probe.local = evaluate_transform(p.local);
    probe.refer = p.refer ? body(*p.refer) : 0;
    scene_.probes.push_back(std::move(probe));
  }

  void statement_(const ast::ContactDecl& c) {
    for (const auto* other : contacts_)
      if (other->name == c.name)
        throw SourceError(c.name_loc, "second contact '" + c.name + "' (the first is at " +
                                          format_line_column(other->name_loc) + "), expected a new contact name");
    contacts_.push_back(&c);
  }

  // One side of a Contact: a body (all its shapes) or a set added to one body (the
  // shapes it brought).
  std::pair<int, std::vector<std::size_t>> contact_side(const ast::NameRef& ref,
                                                        const std::string& contact_name) {
    const std::string expected = "expected a body " + body_range() + ", or a set added to one";
    if (ref.name == scene_.system_name || ref.body_index) {
      const int k = body(ref);
      const Body& b = scene_.bodies[static_cast<std::size_t>(k)];
      if (b.collision.empty())
        throw SourceError(ref.loc, "body '" + b.name + "' with no geometry (no Set adds to it) in contact '" +
                                       contact_name + "', expected a body with shapes or parts");
      return {k, index_range(0, b.collision.size())};
    }
    const auto it = items_.find(ref.name);
    if (it == items_.end())
      throw SourceError(ref.loc, "unknown name '" + ref.text + "' in contact '" + contact_name + "', " + expected,
                        suggestion(ref.name, known_names()));
    if (it->second.kind != "set")
      throw SourceError(ref.loc, "'" + ref.text + "', a " + it->second.kind + " in contact '" +
                                     contact_name + "', " + expected);
    const auto placed = placements_.find(ref.name);
    if (placed == placements_.end())
      throw SourceError(ref.loc, "set '" + ref.text + "' in contact '" + contact_name +
                                     "' is not added to a body, expected a set added to a body");
    std::vector<std::size_t> shapes;
    const int k = placed->second.front().body;
    for (const auto& p : placed->second) {
      if (p.body != k)
        throw SourceError(ref.loc, "set '" + ref.text + "' in contact '" + contact_name +
                                       "' is added to two bodies, '" + body_name(k) + "' and '" +
                                       body_name(p.body) + "', expected a set added to one body");
      shapes.insert(shapes.end(), p.shapes.begin(), p.shapes.end());
    }
    return {k, shapes};
  }

  // A mesh in a contact must bound a solid, or its depth means nothing.
  void require_closed(const ast::NameRef& ref, const std::string& contact_name, int k,
                      const std::vector<std::size_t>& shapes) {
    for (std::size_t i : shapes) {
      const auto& shape = scene_.bodies[static_cast<std::size_t>(k)].collision[i];
      const auto* mesh = std::get_if<geometry::MeshShape>(&shape.geometry);
      if (!mesh) continue;
      try {
        geometry::closed_shells(*mesh->soup);
      } catch (const geometry::MeshError& e) {
        std::string reason = e.what();
        if (const auto pos = reason.find(": error: "); pos != std::string::npos)
          reason = reason.substr(pos + 9);
        throw SourceError(ref.loc, shape.source + " in contact '" + contact_name +
                                       "' is not a closed surface: " + reason);
      }
    }
  }

  void contact(const ast::ContactDecl& c) {
    ContactPair pair;
    pair.name = c.name;
    pair.margin = c.margin;
    std::tie(pair.body_a, pair.shapes_a) = contact_side(c.body_a, c.name);
    std::tie(pair.body_b, pair.shapes_b) = contact_side(c.body_b, c.name);
    if (pair.body_a == pair.body_b)
      throw SourceError(c.body_b.loc, "'" + c.body_b.text + "' on body '" + body_name(pair.body_b) +
                                          "' like '" + c.body_a.text + "' in contact '" + c.name +
                                          "', expected two different bodies (one body's shapes "
                                          "never move apart)");
    require_closed(c.body_a, c.name, pair.body_a, pair.shapes_a);
    require_closed(c.body_b, c.name, pair.body_b, pair.shapes_b);
    scene_.contacts.push_back(std::move(pair));
  }

  void warn(const SourceLoc& loc, const std::string& text) {
    scene_.warnings.push_back(format_location(loc) + ": warning: " + text);
  }

  void warnings() {
    for (const auto& b : scene_.bodies) {
      const auto k = static_cast<std::size_t>(b.index);
      if (!b.meshes.empty() && !b.rendered)
        warn(first_use_[k], "body '" + b.name + "' has geometry but no Render statement: it is not drawn");
      if (b.meshes.empty() && b.rendered)
        warn(render_loc_[k], "body '" + b.name + "' is rendered but has no geometry (no Set adds to it)");
    }
    std::vector<std::pair<SourceLoc, std::string>> unused;
    for (const auto& [name, it] : items_)
      if (!it.used) unused.emplace_back(it.loc, it.kind + " '" + name + "'");
    std::sort(unused.begin(), unused.end(), [](const auto& a, const auto& b) {
      return std::tie(a.first.line, a.first.column) < std::tie(b.first.line, b.first.column);
    });
    for (const auto& [loc, what] : unused) warn(loc, what + " is never added to a set or body");
  }

  const ast::Script& script_;
  const BuildOptions& options_;
  Scene scene_;
  std::map<std::string, Item> items_;
  std::optional<PartSearchPath> search_path_;
  std::map<std::string, std::vector<Placement>> placements_;  // set name -> where it went
  std::vector<const ast::ContactDecl*> contacts_;  // in script order, resolved at the end
  std::vector<SourceLoc> first_use_;   // first Set adding to each body
  std::vector<SourceLoc> render_loc_;  // Render naming each body
};

}  // namespace

Scene build_scene(const ast::Script& script, const BuildOptions& options) {
  return Builder(script, options).run();
}

}  // namespace bondsim::visual
