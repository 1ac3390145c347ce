// Action templates compiled to radix-id arithmetic (CompiledLiteral, btforge/model/grounder/grounder.hpp),
// and the literal a compiled template names under a binding. compile_actions() is called by
// run(); literal_of() by emit.cpp and match.cpp.
#include "btforge/model/grounder/grounder.hpp"

namespace btforge::model::grounder {

CompiledLiteral Grounder::compile(const LiteralTemplate& lt) const {
  const Predicate& pred = d_.predicates[static_cast<std::size_t>(lt.predicate)];
  const auto p = static_cast<std::size_t>(lt.predicate);
  CompiledLiteral c;
  // A negated literal of a predicate without a negated table cannot happen: every negated
  // precondition gave its predicate one (find_static_and_negated).
  c.base = lt.negated ? g_.first_negated_of[p] : g_.first_literal_of[p];
  c.block = lt.negated ? d_.predicates.size() + p : p;
  c.is_static = static_[p] != 0;
  c.args = lt.args;
  std::int64_t stride = 1;
  c.stride.assign(pred.params.size(), 0);
  c.position.assign(pred.params.size(), nullptr);
  for (std::size_t i = pred.params.size(); i-- > 0;) {
    c.stride[i] = stride;
    c.position[i] = g_.position_in_type[static_cast<std::size_t>(pred.params[i])].data();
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
    const ObjectId o = c.args[i].is_param ? args[static_cast<std::size_t>(c.args[i].index)] : c.args[i].index;
    if (o < 0) return -1;
    const std::int32_t pos = c.position[i][o];
    if (pos < 0) return -1;
    id += c.stride[i] * pos;
  }
  return static_cast<LiteralId>(id);
}

}  // namespace btforge::model::grounder
