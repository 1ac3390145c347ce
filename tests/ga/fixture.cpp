#include <fstream>
#include <sstream>

#include "ga_fixture.hpp"

namespace btforge::ga::testing {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace btforge::ga::testing
