#pragma once
// A direct interpreter of PDDL's semantics for the ADL tests: it reads the s-expressions itself
// and evaluates conditions and effects on a set of ground atoms, sharing nothing with btforge's
// compilation (btforge/model/pddl_reader/formulas.cpp, btforge/model/grounder/conditional.cpp) but the lexer.
#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "btforge/model/pddl_lexer.hpp"

namespace btforge::test {

class PddlSemantics {
 public:
  using SExpr = model::pddl::SExpr;
  using State = std::set<std::string>;  // "p a b" per atom that holds
  using Env = std::map<std::string, std::string>;

  struct Action {
    std::string name;
    std::vector<std::pair<std::string, std::string>> params;  // (?x, type)
    const SExpr* pre = nullptr;
    const SExpr* eff = nullptr;
  };

  PddlSemantics(const std::string& domain, const std::string& problem) {
    std::vector<model::Diagnostic> diags;
    if (!model::pddl::parse_sexpr(domain, model::FileName("d.pddl"), d_, diags) ||
        !model::pddl::parse_sexpr(problem, model::FileName("p.pddl"), p_, diags))
      throw std::runtime_error("unparsable");
    for (std::size_t i = 2; i < d_.root().items.size(); ++i) {
      const SExpr& s = d_.root().items[i];
      const std::string h = s.head();
      if (h == ":types") {
        for (auto& [name, parent] : typed(s, 1)) parent_[name] = parent;
      } else if (h == ":constants") {
        for (auto& [name, type] : typed(s, 1)) declare(name, type);
      } else if (h == ":action") {
        Action a;
        a.name = std::string(s.items[1].atom);
        for (std::size_t k = 2; k + 1 < s.items.size(); k += 2) {
          const std::string key(s.items[k].atom);
          if (key == ":parameters") a.params = typed(s.items[k + 1], 0);
          if (key == ":precondition") a.pre = &s.items[k + 1];
          if (key == ":effect") a.eff = &s.items[k + 1];
        }
        actions_.push_back(a);
      } else if (h == ":derived") {
        rules_.push_back({&s.items[1], &s.items[2], 0});
        derived_.insert(s.items[1].head());
      }
    }
    stratify();
    for (std::size_t i = 2; i < p_.root().items.size(); ++i) {
      const SExpr& s = p_.root().items[i];
      const std::string h = s.head();
      if (h == ":objects") {
        for (auto& [name, type] : typed(s, 1)) declare(name, type);
      } else if (h == ":init") {
        for (std::size_t k = 1; k < s.items.size(); ++k)
          if (s.items[k].is_list && s.items[k].head() != "=") init_.insert(ground(s.items[k], {}));
      } else if (h == ":goal") {
        goal_ = &s.items[1];
      }
    }
    init_ = closed(init_);
  }

  // `basic` (its derived atoms ignored) with every derived atom its rules give.
  State closed(const State& basic) const {
    State s;
    for (const std::string& atom : basic)
      if (!derived_.count(atom.substr(0, atom.find(' ')))) s.insert(atom);
    int top = 0;
    for (const Rule& r : rules_) top = std::max(top, r.stratum);
    for (int k = 0; k <= top; ++k)
      for (bool more = true; more;) {
        more = false;
        for (const Rule& r : rules_) {
          if (r.stratum != k) continue;
          const auto vars = typed(*r.head, 1);
          each(vars, 0, {}, [&](const Env& e) {
            std::string atom = r.head->head();
            for (const auto& v : vars) atom += " " + e.at(v.first);
            if (!s.count(atom) && holds(*r.body, e, s)) {
              s.insert(atom);
              more = true;
            }
          });
        }
      }
    return s;
  }

  const State& init() const { return init_; }
  const std::vector<Action>& actions() const { return actions_; }
  const std::vector<std::string>& objects_of(const std::string& type) const {
    static const std::vector<std::string> none;
    auto it = objects_.find(type);
    return it == objects_.end() ? none : it->second;
  }
  const Action* find(const std::string& name) const {
    for (const Action& a : actions_)
      if (a.name == name) return &a;
    return nullptr;
  }

  bool holds(const SExpr& f, const Env& env, const State& s) const {
    if (f.items.empty()) return true;
    const std::string h = f.head();
    if (h == "and") {
      for (std::size_t i = 1; i < f.items.size(); ++i)
        if (!holds(f.items[i], env, s)) return false;
      return true;
    }
    if (h == "or") {
      for (std::size_t i = 1; i < f.items.size(); ++i)
        if (holds(f.items[i], env, s)) return true;
      return false;
    }
    if (h == "not") return !holds(f.items[1], env, s);
    if (h == "imply") return !holds(f.items[1], env, s) || holds(f.items[2], env, s);
    if (h == "=") return term(f.items[1], env) == term(f.items[2], env);
    if (h == "forall" || h == "exists") {
      const bool all = h == "forall";
      bool result = all;
      each(typed(f.items[1], 0), 0, env, [&](const Env& e) {
        if (holds(f.items[2], e, s) != all) result = !all;
      });
      return result;
    }
    return s.count(ground(f, env)) > 0;
  }

  bool goal_holds(const State& s) const { return holds(*goal_, {}, s); }

  // The successor of `s` under `a` with `args`, or false when the precondition fails.
  bool apply(const Action& a, const std::vector<std::string>& args, const State& s, State& out) const {
    Env env;
    for (std::size_t i = 0; i < a.params.size(); ++i) env[a.params[i].first] = args[i];
    if (a.pre && !holds(*a.pre, env, s)) return false;
    State add, del;
    if (a.eff) effects(*a.eff, env, s, add, del);
    out = s;
    for (const auto& x : del) out.erase(x);
    for (const auto& x : add) out.insert(x);
    if (!rules_.empty()) out = closed(out);
    return true;
  }

  // Every binding of `a`'s parameters to objects of their types.
  template <class F>
  void bindings(const Action& a, F&& visit) const {
    each(a.params, 0, {}, [&](const Env& e) {
      std::vector<std::string> args;
      for (const auto& p : a.params) args.push_back(e.at(p.first));
      visit(args);
    });
  }

 private:
  struct Rule {
    const SExpr* head;
    const SExpr* body;
    int stratum;
  };
  // The derived predicates `f` uses, each with whether it sits under a negation (an odd number
  // of nots and imply antecedents).
  void uses(const SExpr& f, bool negative, std::vector<std::pair<std::string, bool>>& out) const {
    if (!f.is_list || f.items.empty()) return;
    const std::string h = f.head();
    if (h == "not") return uses(f.items[1], !negative, out);
    if (h == "imply") {
      uses(f.items[1], !negative, out);
      return uses(f.items[2], negative, out);
    }
    if (h == "forall" || h == "exists") return uses(f.items[2], negative, out);
    if (h == "and" || h == "or") {
      for (std::size_t i = 1; i < f.items.size(); ++i) uses(f.items[i], negative, out);
      return;
    }
    if (derived_.count(h)) out.push_back({h, negative});
  }
  void stratify() {
    std::map<std::string, int> level;
    for (bool changed = true; changed;) {
      changed = false;
      for (const Rule& r : rules_) {
        std::vector<std::pair<std::string, bool>> used;
        uses(*r.body, false, used);
        int& mine = level[r.head->head()];
        for (const auto& [q, negative] : used) {
          const int need = level[q] + (negative ? 1 : 0);
          if (mine < need) {
            mine = need;
            changed = true;
          }
        }
        if (mine > static_cast<int>(rules_.size())) throw std::runtime_error("not stratifiable");
      }
    }
    for (Rule& r : rules_) r.stratum = level[r.head->head()];
  }
  std::vector<std::pair<std::string, std::string>> typed(const SExpr& list, std::size_t from) const {
    std::vector<std::pair<std::string, std::string>> out;
    std::size_t pending = out.size();
    for (std::size_t i = from; i < list.items.size(); ++i) {
      if (list.items[i].is_atom("-")) {
        const std::string type(list.items[++i].atom);
        for (; pending < out.size(); ++pending) out[pending].second = type;
        continue;
      }
      out.push_back({std::string(list.items[i].atom), "object"});
    }
    return out;
  }
  void declare(const std::string& name, std::string type) {
    std::set<std::string> seen;
    for (;;) {
      objects_[type].push_back(name);
      if (type == "object" || !seen.insert(type).second) break;
      auto it = parent_.find(type);
      type = it == parent_.end() ? "object" : it->second;
    }
  }
  std::string term(const SExpr& t, const Env& env) const {
    const std::string a(t.atom);
    if (!a.empty() && a[0] == '?') return env.at(a);
    return a;
  }
  std::string ground(const SExpr& atom, const Env& env) const {
    std::string out = atom.head();
    for (std::size_t i = 1; i < atom.items.size(); ++i) out += " " + term(atom.items[i], env);
    return out;
  }
  template <class F>
  void each(const std::vector<std::pair<std::string, std::string>>& vars, std::size_t i, Env env, F&& visit) const {
    if (i == vars.size()) return visit(env);
    for (const std::string& o : objects_of(vars[i].second)) {
      env[vars[i].first] = o;
      each(vars, i + 1, env, visit);
    }
  }
  void effects(const SExpr& e, const Env& env, const State& s, State& add, State& del) const {
    if (e.items.empty()) return;
    const std::string h = e.head();
    if (h == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) effects(e.items[i], env, s, add, del);
    } else if (h == "not") {
      del.insert(ground(e.items[1], env));
    } else if (h == "forall") {
      each(typed(e.items[1], 0), 0, env, [&](const Env& x) { effects(e.items[2], x, s, add, del); });
    } else if (h == "when") {
      if (holds(e.items[1], env, s)) effects(e.items[2], env, s, add, del);
    } else if (h != "increase") {
      add.insert(ground(e, env));
    }
  }

  model::pddl::Tree d_, p_;  // own the nodes that Action::pre and eff point into
  std::map<std::string, std::string> parent_;
  std::map<std::string, std::vector<std::string>> objects_;
  std::vector<Action> actions_;
  std::vector<Rule> rules_;
  std::set<std::string> derived_;
  State init_;
  const SExpr* goal_ = nullptr;
};

}  // namespace btforge::test
