#pragma once
// Syntax tree -> Scene: resolves names (shapes, parts, sets, bodies), builds the
// primitives, finds and loads the parts, places every item by its transform.
//
// Meaning of the statements (docs/scene-language.md has the whole language):
//  - the system statement makes bodies 0..n for n joints: body 0 is "SYSTEM" (the
//    system's base, fixed in the model frame), body k is "SYSTEM#k", moved by joint k;
//  - a shape or part statement declares a named item in its own frame;
//  - "Set NAME add ITEM (T) ..." copies the items' current geometry, each placed by its
//    T, into set NAME (created, or extended if it exists); "Set SYSTEM add" and
//    "Set SYSTEM#k add" put it into body 0 / body k.  Copying (not referencing) means a
//    later addition to a set does not change what was taken from it before;
//  - "Render BODY color r g b" marks the body drawn in that colour (clamped to 0..1);
//  - "Probe NAME BODY (T) refer BODY2" is the origin of T in BODY, reported in BODY2's
//    frame (refer omitted: body 0, the model frame).
// Errors are SourceError at the name or keyword concerned.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "visual/scene/scene.h"
#include "visual/script/ast.h"

namespace bondsim::visual {

struct BuildOptions {
  std::vector<std::filesystem::path> part_dirs;  // --parts DIR, in order
  // BONDSIM_PARTS; nullopt: read it from the environment.
  std::optional<std::string> env_parts;
};

Scene build_scene(const ast::Script& script, const BuildOptions& options);

}  // namespace bondsim::visual
