// The scalar readers of every domain section (btforge/model/yaml_scalars.hpp).
#include "btforge/model/yaml_scalars.hpp"

#include <cstdint>

#include "btforge/io/text.hpp"

namespace btforge::model {

bool parse_bool(const YAML::Node& v, bool& out) {
  if (!v.IsScalar()) return false;
  const std::string& s = v.Scalar();
  if (s == "true")
    out = true;
  else if (s == "false")
    out = false;
  else
    return false;
  return true;
}

bool parse_whole(const YAML::Node& v, long long lo, long long hi, long long& out) {
  std::uint64_t x = 0;
  if (!v.IsScalar() || !io::decimal_whole(v.Scalar(), x) || x > static_cast<std::uint64_t>(hi)) return false;
  out = static_cast<long long>(x);
  return out >= lo;
}

bool parse_number(const YAML::Node& v, double& out) { return v.IsScalar() && io::decimal_number(v.Scalar(), out); }

}  // namespace btforge::model
