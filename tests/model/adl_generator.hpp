#pragma once
// Random small ADL tasks (forall, exists, when, imply, or, =) over types obj > {t1, t2}: the
// compilation's property test (tests/model/adl_test.cpp) holds them against the interpreter, and
// the planner's (tests/planner/pabt_conditional_test.cpp) plans them with native effects.
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/pddl_reader.hpp"

namespace btforge::test {

// Random formulas over types obj > {t1, t2}, constants a b (t1) c (t2), problem object d (t2).
class AdlGenerator {
 public:
  explicit AdlGenerator(unsigned seed) : rng_(seed) {}

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  using Vars = std::vector<std::pair<std::string, std::string>>;  // (?v, type)

  std::string arg(const std::string& need, const Vars& vars) {
    std::vector<std::string> c;
    for (const auto& [v, t] : vars)
      if (need == "obj" || t == need) c.push_back(v);
    if (need == "obj" || need == "t1") c.insert(c.end(), {"a", "b"});
    if (need == "obj") c.push_back("c");
    return c[bt::to_index(pick(static_cast<int>(c.size())))];
  }

  std::string atom(const Vars& vars, bool effect) {
    const int k = pick(4);
    if (effect) touched_.insert(k);
    if (k == 0) return "(pp " + arg("obj", vars) + ")";
    if (k == 1) return "(qq " + arg("t1", vars) + ")";
    if (k == 2) return "(rr " + arg("obj", vars) + " " + arg("obj", vars) + ")";
    return "(ss)";
  }

  std::string quantified(const char* q, int depth, Vars vars) {
    static const char* types[] = {"obj", "t1", "t2"};
    const std::string v = "?v" + std::to_string(next_var_++);
    const std::string t = types[pick(3)];
    vars.push_back({v, t});
    return std::string("(") + q + " (" + v + " - " + t + ") " + formula(depth - 1, vars) + ")";
  }

  std::string formula(int depth, const Vars& vars) {
    const int k = depth <= 0 ? pick(3) : pick(10);
    switch (k) {
      case 0:
      case 1: return atom(vars, false);
      case 2:
        return vars.empty() ? "(not " + atom(vars, false) + ")"
                            : "(= " + arg("obj", vars) + " " + arg("obj", vars) + ")";
      case 3: return "(not " + formula(depth - 1, vars) + ")";
      case 4:
      case 5: {
        std::string out = k == 4 ? "(and" : "(or";
        for (int i = 0, n = 2 + pick(2); i < n; ++i) out += " " + formula(depth - 1, vars);
        return out + ")";
      }
      case 6: return "(imply " + formula(depth - 1, vars) + " " + formula(depth - 1, vars) + ")";
      case 7: return quantified("forall", depth, vars);
      default: return quantified("exists", depth, vars);
    }
  }

  std::string literal(const Vars& vars) {
    const std::string a = atom(vars, true);
    return pick(2) ? a : "(not " + a + ")";
  }

  std::string effect(int depth, const Vars& vars) {
    std::string out = "(and";
    for (int i = 0, n = 1 + pick(3); i < n; ++i) {
      const int k = depth <= 0 ? 0 : pick(4);
      if (k <= 1) {
        out += " " + literal(vars);
      } else if (k == 2) {
        out += " (when " + formula(1, vars) + " (and " + literal(vars) + " " + literal(vars) + "))";
      } else {
        static const char* types[] = {"obj", "t1", "t2"};
        Vars inner = vars;
        const std::string v = "?v" + std::to_string(next_var_++);
        inner.push_back({v, types[pick(3)]});
        out += " (forall (" + v + " - " + inner.back().second + ") " + effect(depth - 1, inner) + ")";
      }
    }
    return out + ")";
  }

  std::string domain() {
    const Vars act = {{"?x", "obj"}, {"?y", "t1"}}, act2 = {{"?z", "t2"}};
    const std::string pre1 = formula(3, act), eff1 = effect(2, act);
    const std::string pre2 = formula(2, act2), eff2 = effect(2, act2);
    return "(define (domain rnd) (:requirements :adl :typing :equality)\n"
           " (:types t1 t2 - obj)\n (:constants a b - t1 c - t2)\n"
           " (:predicates (pp ?x - obj) (qq ?x - t1) (rr ?x ?y - obj) (ss))\n"
           " (:action act :parameters (?x - obj ?y - t1)\n  :precondition " +
           pre1 + "\n  :effect " + eff1 +
           ")\n"
           " (:action act2 :parameters (?z - t2)\n  :precondition " +
           pre2 + "\n  :effect " + eff2 + "))\n";
  }

  std::string problem() {
    std::string init;
    for (const auto& atom : all_atoms())
      if (pick(2)) init += " (" + atom + ")";
    return "(define (problem rp) (:domain rnd) (:objects d - t2)\n (:init" + init + ")\n (:goal " + formula(2, {}) +
           "))\n";
  }

  // problem() drawn again while the reader refuses its goal for a literal and its negation
  // among the goal's conjuncts (an error, docs/file-formats.md), which the draw may produce.
  std::string accepted_problem(const std::string& domain) {
    std::string p = problem();
    for (int redraw = 0; redraw < 20; ++redraw) {
      const model::LoadResult r = model::load_pddl_text(domain, "d.pddl", p, "p.pddl");
      if (r.domain || r.diagnostics.empty() ||
          r.diagnostics.front().message.find("no state satisfies both") == std::string::npos)
        break;
      p = problem();
    }
    return p;
  }

  // Every ground atom, as the semantics names it ("rr a d").
  static std::vector<std::string> all_atoms() {
    const std::vector<std::string> obj = {"a", "b", "c", "d"}, t1 = {"a", "b"};
    std::vector<std::string> out;
    for (const auto& x : obj) out.push_back("pp " + x);
    for (const auto& x : t1) out.push_back("qq " + x);
    for (const auto& x : obj)
      for (const auto& y : obj) out.push_back("rr " + x + " " + y);
    out.push_back("ss");
    return out;
  }

  std::mt19937 rng_;

 private:
  int next_var_ = 0;
  std::set<int> touched_;
};

}  // namespace btforge::test
