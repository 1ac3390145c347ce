#include "btforge/model/yaml_location.hpp"

namespace btforge::model {

SourceLoc location_of(const YAML::Node& node, const std::string& file) {
  SourceLoc loc{file, 0, 0};
  try {
    if (!node.IsDefined()) return loc;
    const YAML::Mark m = node.Mark();
    if (m.line >= 0) {
      loc.line = m.line + 1;
      loc.column = m.column + 1;
    }
  } catch (const YAML::Exception&) {
    // An invalid node (a lookup into a scalar, say) has no mark: the location is the file.
  }
  return loc;
}

}  // namespace btforge::model
