# Files every module shares: atomic replacement of result files, capped reading of inputs, the
# run-directory lock, the Ctrl-C/SIGTERM handling and text that may hold stray bytes (messages, JSON). Below bt, so every module, the CLI
# included, may use it.
add_library(btforge_io
  atomic_file.cpp
  input_file.cpp
  interrupt.cpp
  run_lock.cpp
  text.cpp
)
target_link_libraries(btforge_io PUBLIC nlohmann_json::nlohmann_json)

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_io
  atomic_file.hpp
  input_file.hpp
  interrupt.hpp
  run_lock.hpp
  text.hpp
)
