#include "btforge/sim/world_agreement.hpp"

#include <string>
#include <vector>

namespace btforge::sim::physics {

namespace {

bool is_table(const SceneConfig& config, model::ObjectId object) {
  const int p = config.place_index(object);
  return p >= 0 && config.place(p).kind == PlaceKind::Table;
}

// The tables a term can name: the constant itself, or every table of the parameter's type.
std::vector<model::ObjectId> tables_of(const SceneConfig& config, const model::Domain& domain,
                                       const model::ActionTemplate& action, const model::Term& term) {
  std::vector<model::ObjectId> out;
  if (!term.is_param) {
    if (is_table(config, term.index)) out.push_back(term.index);
    return out;
  }
  const model::TypeId type = action.param_types[bt::to_index(term.index)];
  for (model::ObjectId o : domain.type(type).objects)
    if (is_table(config, o)) out.push_back(o);
  return out;
}

}  // namespace

void check_effects_against_physics(SectionReader& reader, const SceneConfig& config, const model::Domain& domain) {
  for (const model::ActionTemplate& action : domain.actions) {
    for (const model::LiteralTemplate& del : action.del) {
      const PredicateBinding* binding = config.predicate_binding(del.predicate);
      if (!binding || binding->test != GeometricTest::Clear || del.args.size() != 1) continue;
      const auto tables = tables_of(config, domain, action, del.args[0]);
      if (tables.empty()) continue;
      const std::string& pred = domain.predicate(del.predicate).name;
      const std::string table = domain.object(tables.front()).name;
      const model::Term& arg = del.args[0];
      const std::string arg_name = arg.is_param ? action.param_names[bt::to_index(arg.index)] : table;
      std::string how = arg.is_param ? " can be " + table + " (a place of kind table)" : " is a place of kind table";
      reader.error_at(
          del.loc,
          "action " + action.name + " deletes " + pred + "(" + arg_name + "), but " + arg_name + how + " and " + pred +
              "(" + table + ") always holds in the physics world, so the symbolic world would let the " +
              "table hold one brick and the worlds disagree; give " + action.name + " a support type without " + table +
              " (e.g. stackable: [brick, spot]) and put bricks on the table with an action that deletes " +
              "nothing of it (place_on_table: params {x: brick, t: table_top}, add [on(x, t), hand_empty], " +
              "del [holding(x)], skill place onto t), as domains/tower3.yaml does");
    }
  }
}

}  // namespace btforge::sim::physics
