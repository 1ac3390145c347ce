// The YAML entry points declared in btforge/model/domain.hpp: load_domain_text, which refuses a
// second YAML document and runs one yaml_reader::Reader (btforge/model/yaml_reader/reader.hpp)
// over the text, and load_domain_file (the file read through read_source_file). Anyone may call these.
#include "btforge/model/domain.hpp"

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "btforge/model/yaml_reader/reader.hpp"

namespace btforge::model {

LoadResult load_domain_text(const std::string& text, const std::string& file) {
  // A second YAML document would be ignored silently: name it instead.
  if (text.find("\n---") != std::string::npos || text.find("\n...") != std::string::npos) {
    try {
      const std::vector<YAML::Node> documents = YAML::LoadAll(text);
      if (documents.size() > 1) {
        const YAML::Mark m = documents[1].Mark();
        LoadResult r;
        r.diagnostics.push_back(
            Diagnostic{Severity::Error, SourceLoc{file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0},
                       "a domain file holds one YAML document; this is document 2"});
        return r;
      }
    } catch (const YAML::Exception&) {
      // the loader reports the syntax error with its location
    }
  }
  return yaml_reader::Reader(text, file).run();
}

LoadResult load_domain_file(const std::string& path) {
  LoadResult r;
  const std::optional<std::string> read = read_source_file(path, "domain", r.diagnostics);
  if (!read) return r;
  return load_domain_text(*read, path);
}

}  // namespace btforge::model
