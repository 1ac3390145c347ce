# Files every module shares: atomic replacement of result files, capped reading of inputs, the
# run-directory lock and the Ctrl-C/SIGTERM handling. Below bt, so every module, the CLI
# included, may use it.
add_library(btforge_io
  atomic_file.cpp
  input_file.cpp
  interrupt.cpp
  run_lock.cpp
)

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_io
  atomic_file.hpp
  input_file.hpp
  interrupt.hpp
  run_lock.hpp
)
