// The top level of a YAML domain file (btforge/model/yaml_reader/reader.hpp): the map of sections, a
// misspelt or duplicate section, the required ones, and the order the sections are read in
// (types before predicates before actions, action names before any literal). The sections
// other modules own (`physics:`, `ga:`) are kept as model::Section for them.
#include "btforge/model/yaml_reader/reader.hpp"

#include <algorithm>
#include <exception>
#include <optional>
#include <tuple>
#include <unordered_set>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/diagnostic_list.hpp"
#include "btforge/model/goal_checks.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/yaml_reader/shapes.hpp"

namespace btforge::model::yaml_reader {

namespace {

// The first tab among a line's leading blanks, outside a comment line.
std::optional<SourceLoc> indentation_tab(const std::string& text, const std::string& file) {
  int line = 1;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t i = start;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) {
      if (text[i] == '\t') {
        const std::size_t rest = text.find_first_not_of(" \t", i);
        const bool blank_or_comment =
            rest == std::string::npos || text[rest] == '\n' || text[rest] == '\r' || text[rest] == '#';
        if (!blank_or_comment) return SourceLoc{file, line, static_cast<int>(i - start) + 1};
        break;
      }
      ++i;
    }
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;
    start = end + 1;
    ++line;
  }
  return std::nullopt;
}

}  // namespace

LoadResult Reader::run() {
  domain_.file = file_;
  try {
    parse();
  } catch (const YAML::Exception& e) {
    // Defensive: every yaml-cpp access in the reader is guarded, but a throw must never escape.
    error(SourceLoc{file_, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0},
          std::string("cannot read the domain: ") + e.msg);
  } catch (const std::exception& e) {
    error(SourceLoc{file_, 0, 0}, std::string("cannot read the domain: ") + e.what());
  }
  std::stable_sort(diags_.begin(), diags_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.loc.line, a.loc.column) < std::tie(b.loc.line, b.loc.column);
  });
  cap_diagnostics(diags_, file_);
  LoadResult result;
  if (!has_errors(diags_)) result.domain = std::move(domain_);
  result.diagnostics = std::move(diags_);
  return result;
}

void Reader::parse() {
  YAML::Node root;
  try {
    root = YAML::Load(text_);
  } catch (const YAML::ParserException& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    // yaml-cpp's depth guard (yaml-cpp/depthguard.h) throws with the message "bad file".
    if (e.msg == YAML::ErrorMsg::BAD_FILE) {
      error(SourceLoc{file_, line, e.mark.column >= 0 ? e.mark.column + 1 : 1},
            "YAML syntax error: lists and maps nested too deeply for the YAML reader (a domain nests a few levels)");
      return;
    }
    // yaml-cpp reports a tab in an indentation as whatever it makes of the line ("illegal map
    // value"); the tab is the cause, so it is named at its place.
    if (const std::optional<SourceLoc> tab = indentation_tab(text_, file_); tab && tab->line <= line) {
      error(*tab, "YAML syntax error: a tab in the indentation (YAML indents with spaces only)");
      return;
    }
    error(SourceLoc{file_, line, e.mark.column >= 0 ? e.mark.column + 1 : 1}, "YAML syntax error: " + e.msg);
    return;
  }
  if (root.IsNull() || !root.IsDefined()) {
    error(SourceLoc{file_, 1, 1}, "empty domain file; expected the sections " + join(required_sections(), ", "));
    return;
  }
  if (!root.IsMap()) {
    error(loc_of(root), "a domain file must be a map of sections (domain, types, ...), not " + kind_name(root));
    return;
  }
  root_loc_ = loc_of(root);

  // Which known sections the file names, so a typo is only taken for a section it lacks.
  std::unordered_set<std::string> present;
  for (auto it = root.begin(); it != root.end(); ++it)
    if (it->first.IsScalar()) present.insert(it->first.Scalar());
  // A map none of whose keys is a section, or near one, is some other file (a config, a status
  // file): a few "unknown section" errors say so, one per remaining line would not.
  const auto& known = known_sections();
  const bool foreign = std::none_of(present.begin(), present.end(), [&](const std::string& k) {
    return std::find(known.begin(), known.end(), k) != known.end() || !closest_name(k, known).empty();
  });
  constexpr std::size_t kForeignKeysListed = 5;
  if (foreign && root.size() > kForeignKeysListed) {
    auto it = root.begin();
    for (std::size_t listed = 0; listed < kForeignKeysListed; ++it, ++listed)
      error(loc_of(it->first), it->first.IsScalar()
                                   ? "unknown section " + bt::shown_token(it->first.Scalar())
                                   : "a section name must be a plain name, not " + kind_name(it->first));
    error(loc_of(it->first), "not a btforge domain? none of its " + std::to_string(root.size()) +
                                 " top-level keys is a section; the other " +
                                 std::to_string(root.size() - kForeignKeysListed) +
                                 " are not listed (a domain has the sections " + join(known, ", ") + ")");
    return;
  }

  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) {
      error(loc_of(key), "a section name must be a plain name, not " + kind_name(key));
      continue;
    }
    std::string name = key.Scalar();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      const std::string best = closest_name(name, known);
      if (best.empty()) {
        error(loc_of(key), "unknown section " + bt::shown_token(name) + " (known sections: " + join(known, ", ") + ")");
        continue;
      }
      error(loc_of(key), "unknown section " + bt::shown_token(name) + suggestion(best));
      if (present.count(best)) continue;
      // Read it as the section it was meant to be: its content still gets checked, and the
      // typo does not also surface as "missing section" and a cascade of unknown names.
      present.insert(best);
      name = best;
    }
    if (sections_.count(name)) {
      error(loc_of(key), "duplicate section " + bt::shown_token(name));
      continue;
    }
    sections_.emplace(name, std::make_pair(key, it->second));
  }
  for (const auto& req : required_sections())
    if (!sections_.count(req)) error(root_loc_, "missing required section " + bt::shown_token(req));

  // Without a usable types or predicates section every name that refers to them would be
  // "unknown": report the section once and keep quiet about the cascade.
  types_usable_ = section("types") && (section("types")->second.IsMap() || section("types")->second.IsNull());
  predicates_usable_ =
      section("predicates") && (section("predicates")->second.IsMap() || section("predicates")->second.IsNull());
  if (auto s = section("domain")) parse_name(s->first, s->second);
  if (auto s = section("types")) parse_types(s->first, s->second);
  build_membership();
  if (auto s = section("predicates")) parse_predicates(s->first, s->second);
  if (auto s = section("distinct_parameters")) {
    bool b = true;
    if (!parse_bool(s->second, b))
      error(value_loc(s->first, s->second),
            "distinct_parameters must be true (every action's parameters bind different objects, the " +
                std::string("default) or false (they may coincide unless an action says distinct: true)"));
    else
      distinct_default_ = b;
  }
  // Action names first, so a literal can tell "that is an action" from "unknown".
  if (auto s = section("actions")) collect_action_names(s->second);
  if (auto s = section("actions")) parse_actions(s->first, s->second);
  if (auto s = section("init")) parse_ground_list(s->first, s->second, "init", domain_.init);
  if (auto s = section("goal")) parse_goal(s->first, s->second);
  for (Diagnostic& d : contradictory_goal_literals(domain_)) diags_.push_back(std::move(d));
  if (auto s = section("disturbances")) parse_disturbances(s->first, s->second);
  if (auto s = section("cost")) parse_cost(s->first, s->second);
  if (auto s = section("physics")) domain_.physics = Section(s->second);
  if (auto s = section("ga")) domain_.ga = Section(s->second);
  warn_unused_predicates();
}

const std::pair<YAML::Node, YAML::Node>* Reader::section(const std::string& name) const {
  auto it = sections_.find(name);
  return it == sections_.end() ? nullptr : &it->second;
}

void Reader::parse_name(const YAML::Node& key, const YAML::Node& value) {
  if (!value.IsScalar() || value.Scalar().empty()) {
    error(value_loc(key, value), "'domain' must be the domain's name, not " + kind_name(value));
    return;
  }
  // The name reaches report titles, plot scripts and terminals: it follows the rule every other
  // name follows, and a refused one is echoed inert (bt::shown_token).
  if (!is_identifier(value.Scalar())) {
    error(loc_of(value), "invalid domain name " + bt::shown_token(value.Scalar()) +
                             ": names are letters, digits, '_' and '-', starting with a letter or '_'");
    return;
  }
  domain_.name = value.Scalar();
}

}  // namespace btforge::model::yaml_reader
