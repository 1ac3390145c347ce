// model::location_of: the one place yaml-cpp marks become FILE:LINE:COL.
#include "btforge/model/yaml_location.hpp"

#include <gtest/gtest.h>

namespace btforge::model {
namespace {

TEST(YamlLocation, OneBasedLineAndColumnOfANode) {
  const YAML::Node doc = YAML::Load("a: 1\nb:\n  c: [x, y]\n");
  const SourceLoc c = location_of(doc["b"]["c"][1], "f.yaml");
  EXPECT_EQ(c.file, "f.yaml");
  EXPECT_EQ(c.line, 3);
  EXPECT_EQ(c.column, 10);
  EXPECT_EQ(location_of(doc["a"], "f.yaml").line, 1);
}

TEST(YamlLocation, AMissingNodeIsTheFileAlone) {
  const YAML::Node doc = YAML::Load("a: 1\n");
  const SourceLoc missing = location_of(doc["nope"], "f.yaml");
  EXPECT_EQ(missing.file, "f.yaml");
  EXPECT_EQ(missing.line, 0);
  EXPECT_EQ(missing.column, 0);
  EXPECT_EQ(location_of(YAML::Node(), "g.yaml").file, "g.yaml");
}

}  // namespace
}  // namespace btforge::model
