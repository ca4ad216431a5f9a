# importers/urdf/: `bondsim import urdf` as a library.  URDF text (tinyxml2) -> a
# Document (urdf_document.h) -> a kinematic Tree of rigid bodies (kinematic_tree.h) ->
# the model text (model_text.h) and the scene script with its parts (scene_text.h);
# import_urdf.h writes them.
find_package(tinyxml2 REQUIRED)
add_library(bondsim_urdf_import
  rotations.cpp
  names.cpp
  urdf_document.cpp
  kinematic_tree.cpp
  mesh_uri.cpp
  model_text.cpp
  scene_text.cpp
  import_urdf.cpp
)
target_include_directories(bondsim_urdf_import PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bondsim_urdf_import PUBLIC bondsim_diagnostics bondsim_geometry Eigen3::Eigen
  PRIVATE tinyxml2::tinyxml2)
bondsim_defaults(bondsim_urdf_import)
