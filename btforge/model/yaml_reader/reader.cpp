// The YAML domain reader's (btforge/model/yaml_reader/reader.hpp) diagnostics and locations, used by
// every part of the reader: an error or warning at a node, at a character of a literal, at a
// key whose value is empty, and the check of a declared name's spelling.
#include "btforge/model/yaml_reader/reader.hpp"

#include "btforge/model/names.hpp"
#include "btforge/model/yaml_location.hpp"

namespace btforge::model::yaml_reader {

void Reader::error(SourceLoc loc, std::string msg) {
  diags_.push_back(Diagnostic{Severity::Error, std::move(loc), std::move(msg)});
}

void Reader::warning(SourceLoc loc, std::string msg) {
  diags_.push_back(Diagnostic{Severity::Warning, std::move(loc), std::move(msg)});
}

SourceLoc Reader::loc_of(const YAML::Node& n) const { return location_of(n, file_); }

SourceLoc Reader::loc_in(const Fragment& f, std::size_t offset) const { return location_in(f, offset, file_); }

// The location for a problem with a section or key's value: the value itself, or the key
// when the value is empty (yaml-cpp marks an empty value at the start of the next line).
SourceLoc Reader::value_loc(const YAML::Node& key, const YAML::Node& value) const {
  return value.IsNull() ? loc_of(key) : loc_of(value);
}

bool Reader::check_identifier(const std::string& name, const SourceLoc& loc, const char* what) {
  if (is_identifier(name)) return true;
  error(loc, std::string("invalid ") + what + " name '" + name +
                 "': names are letters, digits, '_' and '-', starting with a letter or '_'");
  return false;
}

}  // namespace btforge::model::yaml_reader
