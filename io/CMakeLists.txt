# File writing every module shares: atomic replacement of result files. Below bt, so every
# module, the CLI included, may use it.
add_library(btforge_io
  atomic_file.cpp
)
