// The YAML entry points declared in btforge/model/domain.hpp: load_domain_text, which refuses a
// second YAML document and runs one yaml_reader::Reader (btforge/model/yaml_reader/reader.hpp)
// over the text, and load_domain_file (the file read through read_source_file). Anyone may call these.
#include "btforge/model/domain.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/diagnostic_list.hpp"
#include "btforge/model/yaml_reader/reader.hpp"

namespace btforge::model {

namespace {

// yaml-cpp's scanner takes a NUL for the start of an escape and reports the bytes after it as
// one ("unknown escape character", a form feed echoed for "\0f"), and a binary file as its
// first such escape: both are named here, before it sees them.
std::optional<Diagnostic> not_text(const std::string& text, const std::string& file) {
  if (std::optional<Diagnostic> binary = binary_content(text, file, "a domain is a YAML text file")) return binary;
  const std::size_t nul = text.find('\0');
  if (nul == std::string::npos) return std::nullopt;
  // The word around the NUL, as the line shows it: a NUL may stand inside a name or a list.
  static const char kDelimiters[] = " \t\r\n[]{},\"'";
  const std::size_t before = text.find_last_of(kDelimiters, nul);
  const std::size_t from = before == std::string::npos ? 0 : before + 1;
  const std::size_t after = text.find_first_of(kDelimiters, nul);
  const std::size_t to = after == std::string::npos ? text.size() : after;
  const bt::ParseError at = bt::error_at_offset(text, nul, "");
  return Diagnostic{Severity::Error, SourceLoc{file, static_cast<int>(at.line), static_cast<int>(at.column)},
                    "NUL byte (\\x00) in " + bt::shown_token(std::string_view(text).substr(from, to - from)) +
                        ": a domain file is text, which holds no NUL byte"};
}

}  // namespace

LoadResult load_domain_text(const std::string& text, const std::string& file) {
  if (std::optional<Diagnostic> d = not_text(text, file)) {
    LoadResult r;
    r.diagnostics.push_back(std::move(*d));
    return r;
  }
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
