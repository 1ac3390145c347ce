// The grounding entry points declared in btforge/model/grounding.hpp: ground() (both overloads), which
// runs one grounder::Grounder (btforge/model/grounder/grounder.hpp) over the Domain, and
// Grounded::find_literal, an atom's LiteralId through the mixed-radix tables. Anyone may call
// these.
#include "btforge/model/grounding.hpp"

#include <algorithm>
#include <memory>
#include <utility>

#include "btforge/model/grounder/grounder.hpp"

namespace btforge::model {

LiteralId Grounded::find_literal(const Atom& atom) const {
  if (!domain || atom.predicate < 0 || static_cast<std::size_t>(atom.predicate) >= first_literal_of.size()) return -1;
  const Predicate& p = domain->predicate(atom.predicate);
  if (atom.args.size() != p.params.size()) return -1;
  const LiteralId base =
      atom.negated ? first_negated_of[bt::to_index(atom.predicate)] : first_literal_of[bt::to_index(atom.predicate)];
  if (base < 0) return -1;
  std::int64_t id = 0;
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    const ObjectId o = atom.args[i];
    const auto& row = position_in_type[bt::to_index(p.params[i])];
    if (o < 0 || static_cast<std::size_t>(o) >= row.size() || row[bt::to_index(o)] < 0) return -1;
    const auto size = static_cast<std::int64_t>(domain->type(p.params[i]).objects.size());
    id = id * size + row[bt::to_index(o)];
  }
  const std::int64_t rid = base + id;
  if (radix_to_id.empty()) return static_cast<LiteralId>(rid);
  return rid < static_cast<std::int64_t>(radix_to_id.size()) ? radix_to_id[bt::to_index(rid)] : -1;
}

std::string Grounded::why_no_achiever(LiteralId l) const {
  std::size_t n = 0;
  const CostLeftOut* first = nullptr;
  for (const CostLeftOut& c : cost_left_out)
    if (c.adds == l && n++ == 0) first = &c;
  if (first == nullptr) return "no action adds it";
  if (n == 1)
    return "no action adds it: its achiever " + first->action + " was left out because its cost " + first->cost +
           " is undefined in the problem's init";
  return "no action adds it: its " + std::to_string(n) + " achievers (" + first->action +
         ", ...) were left out because their costs (" + first->cost + ", ...) are undefined in the problem's init";
}

std::string Grounded::action_text(ActionId a) const {
  const GroundAction& ga = action(a);
  const ActionTemplate& t = domain->action(ga.template_index);
  const std::size_t shown = std::min(t.shown_count(), ga.args.size());
  if (shown == ga.args.size()) return ga.name;
  std::string out = ga.name.substr(0, ga.name.find('(')) + "(";
  for (std::size_t i = 0; i < shown; ++i) out += (i ? "," : "") + domain->object(ga.args[i]).name;
  out += ") with ";
  // PDDL's problem file is the one a YAML domain does not have: its variables are written "?b".
  const std::string mark = domain->problem_file.empty() ? "" : "?";
  for (std::size_t i = shown; i < ga.args.size(); ++i)
    out += (i > shown ? ", " : "") + mark + t.param_names[i] + " = " + domain->object(ga.args[i]).name;
  return out;
}

GroundResult ground(std::shared_ptr<const Domain> d, const GroundLimits& limits) {
  GroundResult result;
  grounder::Grounder g(std::move(d), limits, result);
  if (g.run()) result.grounded = g.take();
  return result;
}

GroundResult ground(const Domain& d, const GroundLimits& limits) {
  return ground(std::make_shared<const Domain>(d), limits);
}

}  // namespace btforge::model
