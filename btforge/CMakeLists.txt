# The btforge libraries, one folder per module, lowest first (docs/ARCHITECTURE.md, "The
# dependency rule"). This folder is the include namespace: the source root is the include
# directory, so a header is included as "btforge/<module>/<file>.hpp" here and as
# <btforge/<module>/<file>.hpp> by an installed consumer. cli/ (the command), tests/, bench/,
# fuzz/ and examples/ sit beside it and are not installed as headers.
add_subdirectory(io)
add_subdirectory(bt)
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(planner)
add_subdirectory(replan)
add_subdirectory(ga)
add_subdirectory(viewer)
