# btforge_public_headers(<target> <header>...): the headers that form <target>'s API, named from
# the module's folder. They are installed under include/ with their path from the source root
# (include/btforge/planner/solve.hpp); every other header of the folder is the module's own and is
# never installed. A public header may include only public headers (cmake/test_install.cmake
# compiles each installed header alone against the install, so a missing one fails `make test`).
function(btforge_public_headers target)
  target_sources(${target} PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${ARGN})
endfunction()
