// Why a Domain cannot be grounded (ids out of range), checked first by Grounder::run()
// (btforge/model/grounder/grounder.hpp). Only a hand-built Domain can fail it: the readers never
// produce one.
#include "btforge/model/grounder/grounder.hpp"

#include <vector>

namespace btforge::model::grounder {

// Why a Domain cannot be grounded (ids out of range): the loader never produces one, but a
// Domain built by hand must not crash the grounder. Empty when consistent.
std::string inconsistency(const Domain& d) {
  const auto n_obj = static_cast<int>(d.objects.size());
  const auto n_type = static_cast<int>(d.types.size());
  const auto n_pred = static_cast<int>(d.predicates.size());
  for (const auto& t : d.types)
    for (ObjectId o : t.objects)
      if (o < 0 || o >= n_obj) return "type '" + t.name + "' lists an unknown object id";
  for (const auto& p : d.predicates)
    for (TypeId t : p.params)
      if (t < 0 || t >= n_type) return "predicate '" + p.name + "' has an unknown parameter type";
  auto check_atom = [&](const Atom& a) -> bool {
    if (a.predicate < 0 || a.predicate >= n_pred) return false;
    const auto& p = d.predicate(a.predicate);
    if (a.args.size() != p.params.size()) return false;
    for (ObjectId o : a.args)
      if (o < 0 || o >= n_obj) return false;
    return true;
  };
  for (const auto& a : d.init)
    if (!check_atom(a)) return "an init literal has an unknown predicate, object or arity";
  for (const auto& a : d.goal)
    if (!check_atom(a)) return "a goal literal has an unknown predicate, object or arity";
  for (const auto& a : d.actions) {
    if (a.param_names.size() != a.param_types.size())
      return "action '" + a.name + "' has parameter names and types of different lengths";
    for (TypeId t : a.param_types)
      if (t < 0 || t >= n_type) return "action '" + a.name + "' has an unknown parameter type";
    for (const auto& c : a.constraints)
      for (const Term* term : {&c.left, &c.right}) {
        if (term->is_param && (term->index < 0 || term->index >= static_cast<int>(a.param_names.size())))
          return "action '" + a.name + "' constrains an unknown parameter index";
        if (!term->is_param && (term->index < 0 || term->index >= n_obj))
          return "action '" + a.name + "' constrains an unknown object";
      }
    if (a.cost.function >= static_cast<int>(d.functions.size()) || a.cost.constant < 0)
      return "action '" + a.name + "' has an unknown cost function or a negative cost";
    if (a.cost.function >= 0) {
      if (a.cost.args.size() != d.function(a.cost.function).params.size())
        return "action '" + a.name + "' uses a cost function with the wrong arity";
      for (const auto& term : a.cost.args)
        if ((term.is_param && (term.index < 0 || term.index >= static_cast<int>(a.param_names.size()))) ||
            (!term.is_param && (term.index < 0 || term.index >= n_obj)))
          return "action '" + a.name + "' has a cost with an unknown parameter or object";
    }
    std::vector<const std::vector<LiteralTemplate>*> lists = {&a.pre, &a.add, &a.del};
    for (const auto& ce : a.conditional) {
      lists.insert(lists.end(), {&ce.condition, &ce.add, &ce.del});
      for (const auto& c : ce.constraints)
        for (const Term* term : {&c.left, &c.right})
          if ((term->is_param && (term->index < 0 || term->index >= static_cast<int>(a.param_names.size()))) ||
              (!term->is_param && (term->index < 0 || term->index >= n_obj)))
            return "action '" + a.name + "' has a conditional effect with an unknown parameter or object";
    }
    if (a.shown_params > static_cast<int>(a.param_names.size()))
      return "action '" + a.name + "' shows more parameters than it has";
    for (const auto* list : lists)
      for (const auto& lt : *list) {
        if (lt.predicate < 0 || lt.predicate >= n_pred) return "action '" + a.name + "' uses an unknown predicate";
        if (lt.args.size() != d.predicate(lt.predicate).params.size())
          return "action '" + a.name + "' uses a predicate with the wrong arity";
        for (const auto& term : lt.args) {
          if (term.is_param && (term.index < 0 || term.index >= static_cast<int>(a.param_names.size())))
            return "action '" + a.name + "' uses an unknown parameter index";
          if (!term.is_param && (term.index < 0 || term.index >= n_obj))
            return "action '" + a.name + "' uses an unknown object";
        }
      }
  }
  for (const auto& v : d.function_values) {
    if (v.function < 0 || v.function >= static_cast<int>(d.functions.size()) || v.value < 0 ||
        v.args.size() != d.function(v.function).params.size())
      return "a function value has an unknown function, the wrong arity or a negative value";
    for (ObjectId o : v.args)
      if (o < 0 || o >= n_obj) return "a function value names an unknown object";
  }
  return {};
}

}  // namespace btforge::model::grounder
