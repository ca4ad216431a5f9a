# The dynamics engine, one directory per pipeline stage:
#   lang/  model text -> syntax tree        graph/  syntax tree -> bond graph -> System
#   dae/   System analysis, residual+Jacobian solve/  IDA integration, initialisation, events
#   sinks/ results (CSV, IPC)                multibody/ mesh builtins, body info
#   plot/  PNG plots of results              cli/   the `bondsim` program
#   fmi/   FMI 2.0 co-simulation export (the FMU library, modelDescription.xml)
#   importers/urdf/  URDF -> model and scene (`bondsim import urdf`)
add_subdirectory(dae)
add_subdirectory(lang)
add_subdirectory(graph)
add_subdirectory(multibody)
add_subdirectory(solve)
add_subdirectory(sinks)
add_subdirectory(plot)
add_subdirectory(fmi)
add_subdirectory(importers/urdf)
add_subdirectory(cli)
