# script/: the paper's scene-script language.  Text -> tokens (lexer) -> syntax tree
# (parser, ast.h) -> Scene (build_scene: names, bodies, shapes, parts).
add_library(bondsim_visual_script
  diagnostic.cpp
  keywords.cpp
  lexer.cpp
  token_cursor.cpp
  parser.cpp
  parse_shapes.cpp
  transform.cpp
  collision_shapes.cpp
  build_scene.cpp
  load_script.cpp
)
target_include_directories(bondsim_visual_script PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_visual_script PUBLIC bondsim_visual_mesh Eigen3::Eigen)
bondsim_defaults(bondsim_visual_script)
