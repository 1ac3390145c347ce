#pragma once
// One number printf-formatted, for the physics world's fault messages ("at t = 1.234 s").
#include <cstdio>
#include <string>

namespace btforge::sim::physics {

inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace btforge::sim::physics
