# One directory per part of the project; one test file per algorithm or stage.
# Tests that need ../shared (the real CAD meshes) skip cleanly when it is absent.
set(BONDSIM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared folder beside the clone")
add_subdirectory(multibody)
add_subdirectory(ipc)
add_subdirectory(render)
add_subdirectory(meshfile)
add_subdirectory(partgen)
add_subdirectory(dae)
add_subdirectory(lang)
add_subdirectory(graph)
add_subdirectory(support)
add_subdirectory(visual)
add_subdirectory(solve)
