// The ground actions (btforge/model/grounder/grounder.hpp): action templates compiled to radix-id
// arithmetic (CompiledLiteral), the literal a compiled template names under a binding, and the
// ground action of a complete binding, in radix ids, with its cost, the negated literals
// following their atoms and the action limit checked. compile_actions() is called by run();
// emit() for every binding by bindings.cpp and explore.cpp; record() also by conditional.cpp.
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>
#include <string>

namespace btforge::model::grounder {

// ----- action templates compiled -----------------------------------------------------------------

CompiledLiteral Grounder::compile(const LiteralTemplate& lt) const {
  const Predicate& pred = d_.predicate(lt.predicate);
  const auto p = bt::to_index(lt.predicate);
  CompiledLiteral c;
  // A negated literal of a predicate without a negated table cannot happen: every negated
  // precondition gave its predicate one (find_static_and_negated).
  c.base = lt.negated ? g_.first_negated_of[p] : g_.first_literal_of[p];
  c.block = lt.negated ? d_.predicates.size() + p : p;
  c.is_static = static_[lt.predicate] != 0;
  // A derived atom changes with the atoms its rules read, whatever adds or deletes it.
  c.monotone = !c.is_static && !pred.derived && (lt.negated ? !added_[lt.predicate] : !deleted_[lt.predicate]);
  c.args = lt.args;
  std::int64_t stride = 1;
  c.stride.assign(pred.params.size(), 0);
  c.position.assign(pred.params.size(), nullptr);
  for (std::size_t i = pred.params.size(); i-- > 0;) {
    c.stride[i] = stride;
    c.position[i] = g_.position_in_type[bt::to_index(pred.params[i])].data();
    stride *= static_cast<std::int64_t>(type_size(pred.params[i]));
  }
  return c;
}

void Grounder::compile_actions() {
  compiled_.resize(d_.actions.size());
  for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
    const ActionTemplate& a = d_.actions[ai];
    for (const auto& lt : a.pre) compiled_[ai].pre.push_back(compile(lt));
    for (const auto& lt : a.add) compiled_[ai].add.push_back(compile(lt));
    for (const auto& lt : a.del) compiled_[ai].del.push_back(compile(lt));
    for (const auto& ce : a.conditional) {
      CompiledEffect c;
      for (const auto& lt : ce.condition) c.condition.push_back(compile(lt));
      for (const auto& lt : ce.add) c.add.push_back(compile(lt));
      for (const auto& lt : ce.del) c.del.push_back(compile(lt));
      compiled_[ai].conditional.push_back(std::move(c));
    }
  }
}

// The literal a compiled template names under `args`; -1 when an argument is unbound or not
// of its slot's type (only possible in a hand-built domain).
LiteralId Grounder::literal_of(const CompiledLiteral& c, const std::vector<ObjectId>& args) {
  std::int64_t id = c.base;
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    const ObjectId o = c.args[i].is_param ? args[bt::to_index(c.args[i].index)] : c.args[i].index;
    if (o < 0) return -1;
    const std::int32_t pos = c.position[i][o];
    if (pos < 0) return -1;
    id += c.stride[i] * pos;
  }
  return static_cast<LiteralId>(id);
}

// ----- the ground action of a binding ------------------------------------------------------------

// Records the ground action of a complete binding. In reachable mode, preconditions on static
// predicates are left out (they hold: exploration matched them against init) and the add
// effects become reached.
void Grounder::emit(std::size_t ai, const std::vector<ObjectId>& args) {
  if (failed_) return;
  const CompiledAction& ca = compiled_[ai];
  // The fallback grounds every binding so that the planner can say why the goal is unreachable;
  // a binding whose objects init's static facts rule out can never apply and would only name a
  // false cause (a cycle through it, its undefined cost). A static precondition false whatever
  // the binding (`ready`) is the action's own cause, which the explanation names.
  if (fallback_ && !static_pre_holds(ai, args)) return;
  GroundAction ga;
  ga.cost = cost_of(ai, args);
  if (ga.cost < 0) return;
  ga.template_index = static_cast<int>(ai);
  ga.args = args;
  auto push_unique = [](std::vector<LiteralId>& v, LiteralId l) {
    if (std::find(v.begin(), v.end(), l) == v.end()) v.push_back(l);
  };
  for (const auto& c : ca.pre) {
    const LiteralId l = literal_of(c, args);
    if (l < 0) return;
    if (reachable_ && (c.is_static || invariant_holds(c, l))) continue;
    push_unique(ga.pre, l);
  }
  for (const auto& c : ca.add) {
    const LiteralId l = literal_of(c, args);
    if (l < 0) return;
    push_unique(ga.add, l);
  }
  for (const auto& c : ca.del) {
    const LiteralId l = literal_of(c, args);
    if (l < 0) return;
    push_unique(ga.del, l);
  }
  if (!ca.conditional.empty()) {
    split_conditional(ai, args, ga);
    return;
  }
  record(ai, std::move(ga));
}

bool Grounder::invariant_holds(const CompiledLiteral& c, LiteralId l) {
  if (!c.monotone) return false;
  const bool positive = rid_block(l) < d_.predicates.size();
  return in_init(positive ? l : rid_complement(l)) == positive;
}

bool Grounder::static_pre_holds(std::size_t ai, const std::vector<ObjectId>& args) {
  const std::size_t np = d_.predicates.size();
  for (const CompiledLiteral& c : compiled_[ai].pre) {
    if (!c.is_static || std::none_of(c.args.begin(), c.args.end(), [](const Term& t) { return t.is_param; })) continue;
    const LiteralId l = literal_of(c, args);
    if (l < 0) continue;  // emit() drops the binding
    const bool positive = rid_block(l) < np;
    if (in_init(positive ? l : rid_complement(l)) != positive) return false;
  }
  return true;
}

void Grounder::complete(std::vector<LiteralId>& add, std::vector<LiteralId>& del) const {
  auto push_unique = [](std::vector<LiteralId>& v, LiteralId l) {
    if (std::find(v.begin(), v.end(), l) == v.end()) v.push_back(l);
  };
  // Negated literals follow their atoms: adding an atom deletes its negation, deleting one
  // (that the effect does not also add) adds it.
  const std::size_t n_add = add.size();
  for (std::size_t i = 0; i < n_add; ++i)
    if (const LiteralId c = rid_complement(add[i]); c >= 0) push_unique(del, c);
  for (LiteralId l : std::vector<LiteralId>(del)) {
    const LiteralId c = rid_complement(l);
    if (c < 0 || rid_block(l) >= d_.predicates.size()) continue;
    if (std::find(add.begin(), add.begin() + static_cast<std::ptrdiff_t>(n_add), l) ==
        add.begin() + static_cast<std::ptrdiff_t>(n_add))
      push_unique(add, c);
  }
}

void Grounder::record(std::size_t ai, GroundAction ga) {
  complete(ga.add, ga.del);
  if (g_.actions.size() >= id_cap_) {
    fail(d_.actions[ai].loc,
         "grounding reached more than " + std::to_string(id_cap_) + " ground actions, the limit (--max-ground)");
    return;
  }
  ga.duration_ticks = d_.actions[ai].duration_ticks;
  if (reachable_) {
    for (LiteralId l : ga.add) reach(l);
    for (const GroundEffect& e : ga.conditional)
      for (LiteralId l : e.add) reach(l);
  }
  g_.actions.push_back(std::move(ga));
}

int Grounder::cost_of(std::size_t ai, const std::vector<ObjectId>& args) {
  if (!d_.action_costs) return 1;
  if (d_.actions[ai].auxiliary) return 0;
  const CostTemplate& c = d_.actions[ai].cost;
  if (c.function < 0) return c.constant;
  cost_key_.assign(1, c.function);
  for (const Term& t : c.args) cost_key_.push_back(value(t, args));
  auto it = function_values_.find(cost_key_);
  if (it != function_values_.end()) return it->second;
  undefined_cost_.try_emplace(ai, args);
  if (record_left_out_ && cost_left_out_.size() < kMaxCostLeftOut) cost_left_out_.emplace(ai, args);
  return -1;
}

}  // namespace btforge::model::grounder
