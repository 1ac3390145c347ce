#include "btforge/model/yaml_section.hpp"

namespace btforge::model {

Section::Section() : node_(std::make_shared<const YAML::Node>()) {}

Section::Section(const YAML::Node& node) : node_(std::make_shared<const YAML::Node>(node)) {}

bool Section::present() const { return node_->IsDefined() && !node_->IsNull(); }

const YAML::Node& yaml_of(const Section& section) { return *section.node_; }

}  // namespace btforge::model
