// libFuzzer target: the YAML domain loader, then grounding under a small limit (so a fuzzed
// domain cannot make a run allocate for minutes). The loader never throws; a loaded domain either
// grounds or is refused with an error; a grounded domain's tables agree with each other.
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/domain.hpp"
#include "model/grounding.hpp"
#include "fuzz/tower3.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btforge;
  const std::string text(reinterpret_cast<const char*>(data), size);
  model::LoadResult loaded = model::load_domain_text(text, "fuzz.yaml");
  bool has_error = false;
  for (const auto& d : loaded.diagnostics) {
    (void)d.str();
    has_error = has_error || d.severity == model::Severity::Error;
  }
  fuzz::require(loaded.domain.has_value() != has_error, "a domain is returned exactly when there is no error");
  if (!loaded.domain) return 0;

  model::GroundLimits limits;
  limits.max_ground_actions = 2000;
  model::GroundResult g = model::ground(*loaded.domain, limits);
  if (!g.grounded) {
    fuzz::require(!g.diagnostics.empty(), "a refused grounding says why");
    return 0;
  }
  const model::Grounded& grounded = *g.grounded;
  fuzz::require(grounded.action_count() <= limits.max_ground_actions, "ground actions within the limit");
  fuzz::require(grounded.literal_names.size() == grounded.literal_count(), "one name per literal");
  fuzz::require(grounded.vocabulary.conditions().size() == grounded.literal_count(), "conditions == literals");
  fuzz::require(grounded.vocabulary.actions().size() == grounded.action_count(), "vocabulary actions == actions");
  for (std::size_t l = 0; l < grounded.literal_count(); ++l)
    fuzz::require(grounded.find_literal(grounded.literals[l]) == static_cast<model::LiteralId>(l),
                  "find_literal inverts the literal table");
  auto in_range = [&](model::LiteralId id) {
    return id >= 0 && static_cast<std::size_t>(id) < grounded.literal_count();
  };
  for (const auto& a : grounded.actions)
    for (const auto* list : {&a.pre, &a.add, &a.del})
      for (model::LiteralId id : *list) fuzz::require(in_range(id), "action literal ids in range");
  for (model::LiteralId id : grounded.init) fuzz::require(in_range(id), "init ids in range");
  for (model::LiteralId id : grounded.goal) fuzz::require(in_range(id), "goal ids in range");
  return 0;
}
