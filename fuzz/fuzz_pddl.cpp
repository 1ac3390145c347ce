// libFuzzer target: the PDDL reader (btforge/model/pddl_reader.hpp), the input cut into a domain and a
// problem text (fuzz/split.hpp). The reader never throws; it returns a domain exactly when it
// reports no error and every error carries a location or a message; a returned domain has only
// valid names and in-range ids, grounds (under a small limit) or is refused with a reason, and,
// when `convert` can write it as YAML, the YAML reads back to the same ground task.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "fuzz/split.hpp"
#include "fuzz/grounding_checks.hpp"
#include "fuzz/require.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/yaml_writer.hpp"

namespace {

using namespace btforge;

void check_names(const model::Domain& d) {
  std::set<std::string> seen;
  for (const auto& o : d.objects) {
    fuzz::require(model::is_identifier(o.name), "object names are identifiers");
    fuzz::require(seen.insert(o.name).second, "object names are distinct");
  }
  seen.clear();
  for (const auto& t : d.types) {
    fuzz::require(model::is_identifier(t.name), "type names are identifiers");
    fuzz::require(seen.insert(t.name).second, "type names are distinct");
    for (model::ObjectId o : t.objects)
      fuzz::require(o >= 0 && static_cast<std::size_t>(o) < d.objects.size(), "type objects in range");
  }
  seen.clear();
  auto type_ok = [&](model::TypeId t) { return t >= 0 && static_cast<std::size_t>(t) < d.types.size(); };
  for (const auto& p : d.predicates) {
    fuzz::require(model::is_identifier(p.name), "predicate names are identifiers");
    fuzz::require(seen.insert(p.name).second, "predicate names are distinct");
    for (model::TypeId t : p.params) fuzz::require(type_ok(t), "predicate parameter types in range");
  }
  for (const auto& a : d.actions) {
    fuzz::require(model::is_identifier(a.name), "action names are identifiers");
    fuzz::require(!d.find_predicate(a.name), "no action is named as a predicate");
    fuzz::require(a.param_names.size() == a.param_types.size(), "one type per parameter");
    fuzz::require(a.shown_count() <= a.param_names.size(), "shown parameters are parameters");
    for (model::TypeId t : a.param_types) fuzz::require(type_ok(t), "action parameter types in range");
    auto term_ok = [&](const model::Term& term) {
      return term.index >= 0 &&
             static_cast<std::size_t>(term.index) < (term.is_param ? a.param_names.size() : d.objects.size());
    };
    auto literal_ok = [&](const model::LiteralTemplate& l) {
      if (l.predicate < 0 || static_cast<std::size_t>(l.predicate) >= d.predicates.size()) return false;
      if (l.args.size() != d.predicate(l.predicate).params.size()) return false;
      for (const auto& term : l.args)
        if (!term_ok(term)) return false;
      return true;
    };
    for (const auto* list : {&a.pre, &a.add, &a.del})
      for (const auto& l : *list) fuzz::require(literal_ok(l), "action literals are well-formed");
    for (const auto& c : a.constraints) fuzz::require(term_ok(c.left) && term_ok(c.right), "constraint terms in range");
    for (const auto& e : a.conditional) {
      for (const auto* list : {&e.condition, &e.add, &e.del})
        for (const auto& l : *list) fuzz::require(literal_ok(l), "conditional literals are well-formed");
      for (const auto& c : e.constraints)
        fuzz::require(term_ok(c.left) && term_ok(c.right), "conditional constraint terms in range");
    }
  }
  for (const auto* atoms : {&d.init, &d.goal})
    for (const auto& atom : *atoms) {
      fuzz::require(atom.predicate >= 0 && static_cast<std::size_t>(atom.predicate) < d.predicates.size(),
                    "atom predicates in range");
      fuzz::require(atom.args.size() == d.predicate(atom.predicate).params.size(), "atom arity matches its predicate");
      for (model::ObjectId o : atom.args)
        fuzz::require(o >= 0 && static_cast<std::size_t>(o) < d.objects.size(), "atom objects in range");
      (void)d.atom_name(atom);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto [domain_text, problem_text] = fuzz::split_input(input, ";;--problem--\n");
  model::LoadResult loaded = model::load_pddl_text(domain_text, "fuzz-domain.pddl", problem_text, "fuzz-problem.pddl");
  bool has_error = false;
  for (const auto& d : loaded.diagnostics) {
    fuzz::require(!d.message.empty() || d.loc.line > 0, "a diagnostic has a location or a message");
    fuzz::require(!d.str().empty(), "a diagnostic prints");
    has_error = has_error || d.severity == model::Severity::Error;
  }
  fuzz::require(loaded.diagnostics.size() <= 2 * model::kMaxPddlDiagnostics + 2, "diagnostics are capped");
  fuzz::require(loaded.domain.has_value() != has_error, "a domain is returned exactly when there is no error");
  if (!loaded.domain) return 0;
  const model::Domain& domain = *loaded.domain;
  check_names(domain);

  model::GroundLimits limits = fuzz::small_ground_limits();
  limits.max_effect_variants = 64;
  const std::optional<model::Grounded> grounded = fuzz::ground_and_check(domain, limits);
  if (!grounded) return 0;

  // `btforge convert`: what it writes must read back as the same ground task.
  if (!model::yaml_unwritable(domain).empty()) return 0;
  const std::string yaml = model::to_yaml(domain);
  model::LoadResult again = model::load_domain_text(yaml, "fuzz-convert.yaml");
  if (!again.domain) {
    for (const auto& d : again.diagnostics) std::fprintf(stderr, "%s\n", d.str().c_str());
    fuzz::require(false, "the converted YAML loads");
  }
  model::GroundResult g2 = model::ground(*again.domain, limits);
  fuzz::require(g2.grounded.has_value(), "the converted YAML grounds");
  fuzz::require(g2.grounded->literal_names == grounded->literal_names, "the converted YAML has the same literals");
  fuzz::require(g2.grounded->action_count() == grounded->action_count(), "the converted YAML has the same actions");
  return 0;
}
