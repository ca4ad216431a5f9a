# The visualizer, one directory per pipeline stage:
#   script/  scene-script text -> syntax -> Scene      scene/  scene tree, kinematics, probes
#   mesh/    primitives, part loading (assimp)         render/ OSMesa + OpenGL, camera
#   image/   PNG encoding (libpng), off the render thread
#   serve/   the co-simulation server's work (probes, frame schedule, render thread)
#   view/    the browser viewer: HTTP + WebSocket (Beast), the page (three.js)
#   cli/     the `bondsim-visual` program
add_subdirectory(image)
add_subdirectory(render)
add_subdirectory(mesh)
add_subdirectory(script)
add_subdirectory(scene)
add_subdirectory(serve)
add_subdirectory(view)
add_subdirectory(cli)
