# bench/: benchmarks with reproducible commands (see README "Benchmarks").
add_subdirectory(render)
add_subdirectory(ipc)
add_subdirectory(multibody)
add_subdirectory(engine)
add_subdirectory(contact)
add_subdirectory(soak)
