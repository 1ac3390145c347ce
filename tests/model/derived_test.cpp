// Derived predicates (docs/ARCHITECTURE.md, "Derived predicates"): reading and its errors, the
// stratification, the least-fixpoint semantics in states and worlds, and random tasks whose
// ground rules and actions must agree, state by state, with a direct interpretation of the PDDL
// text (tests/model/pddl_semantics.hpp).
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "btforge/model/axioms.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/state.hpp"
#include "btforge/model/strips_world.hpp"
#include "tests/model/pddl_semantics.hpp"
#include "tests/model/against_interpreter.hpp"

namespace btforge::model {
namespace {

std::string read_text(const std::string& name) {
  std::ifstream in(std::string(BTFORGE_SOURCE_DIR) + "/tests/model/derived/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

LoadResult load_pair(const std::string& domain, const std::string& problem) {
  return load_pddl_text(domain, "d.pddl", problem, "p.pddl");
}

std::string first_error(const LoadResult& r) {
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error)
      return d.loc.file.str() + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) + ": " +
             d.message;
  return "";
}

Grounded ground_pair(const std::string& domain, const std::string& problem, bool reachable = true) {
  const LoadResult r = load_pair(read_text(domain), read_text(problem));
  EXPECT_TRUE(r.domain) << first_error(r);
  GroundLimits limits;
  limits.reachable_only = reachable;
  GroundResult g = ground(*r.domain, limits);
  EXPECT_TRUE(g.grounded);
  return std::move(*g.grounded);
}

LiteralId literal(const Grounded& g, const std::string& name) {
  for (std::size_t l = 0; l < g.literal_names.size(); ++l)
    if (g.literal_names[l] == name) return static_cast<LiteralId>(l);
  ADD_FAILURE() << "no literal " << name;
  return 0;
}

ActionId action(const Grounded& g, const std::string& name) {
  for (std::size_t a = 0; a < g.actions.size(); ++a)
    if (g.actions[a].name == name) return static_cast<ActionId>(a);
  ADD_FAILURE() << "no action " << name;
  return 0;
}

// ----- reading ------------------------------------------------------------------------------

TEST(Derived, RulesAreReadAsAxiomTemplatesWithStrata) {
  const LoadResult r = load_pair(read_text("reach-domain.pddl"), read_text("reach-problem.pddl"));
  ASSERT_TRUE(r.domain) << first_error(r);
  const Domain& d = *r.domain;
  const Predicate& reachable = d.predicate(*d.find_predicate("reachable"));
  const Predicate& cut = d.predicate(*d.find_predicate("cut-off"));
  EXPECT_TRUE(reachable.derived);
  EXPECT_TRUE(cut.derived);
  EXPECT_FALSE(d.predicate(*d.find_predicate("open")).derived);
  // cut-off negates reachable: one stratum above it.
  EXPECT_EQ(reachable.stratum, 0);
  EXPECT_EQ(cut.stratum, 1);
  int axioms = 0;
  for (const ActionTemplate& a : d.actions) axioms += a.axiom ? 1 : 0;
  EXPECT_EQ(axioms, 3);  // reachable's two disjuncts, cut-off's one
}

TEST(Derived, DerivedPredicateInAnEffectIsAnErrorAtItsToken) {
  std::string d = read_text("reach-domain.pddl");
  d.replace(d.find(":effect (sealed ?x)"), 19, ":effect (and (sealed ?x) (reachable ?x))");
  const LoadResult r = load_pair(d, read_text("reach-problem.pddl"));
  EXPECT_FALSE(r.domain);
  EXPECT_EQ(first_error(r),
            "d.pddl:19:31: derived predicate 'reachable' in an effect of action 'seal': a derived predicate holds "
            "by its rules only");
}

TEST(Derived, DerivedPredicateInInitIsAnError) {
  std::string p = read_text("reach-problem.pddl");
  p.replace(p.find("(start n1)"), 10, "(start n1) (reachable n3)");
  const LoadResult r = load_pair(read_text("reach-domain.pddl"), p);
  EXPECT_FALSE(r.domain);
  EXPECT_NE(first_error(r).find("p.pddl:4:22: derived predicate 'reachable' in :init"), std::string::npos)
      << first_error(r);
}

TEST(Derived, ANegativeCycleCannotBeStratified) {
  const std::string d =
      "(define (domain cyc) (:requirements :derived-predicates)\n"
      " (:predicates (pa) (qa) (base))\n"
      " (:derived (pa) (and (base) (not (qa))))\n"
      " (:derived (qa) (not (pa)))\n"
      " (:action go :parameters () :precondition (pa) :effect (base)))\n";
  const std::string p = "(define (problem c) (:domain cyc) (:init) (:goal (base)))\n";
  const LoadResult r = load_pair(d, p);
  EXPECT_FALSE(r.domain);
  const std::string e = first_error(r);
  EXPECT_NE(e.find("cannot be stratified"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("d.pddl:", 0), 0u) << e;
  // A positive cycle is fine (a least fixpoint), and so is negation across strata.
  const std::string ok =
      "(define (domain cyc) (:requirements :derived-predicates)\n"
      " (:predicates (pa) (qa) (ra) (base))\n"
      " (:derived (pa) (or (base) (qa)))\n"
      " (:derived (qa) (pa))\n"
      " (:derived (ra) (not (qa)))\n"
      " (:action go :parameters () :precondition (ra) :effect (base)))\n";
  const LoadResult fine = load_pair(ok, p);
  ASSERT_TRUE(fine.domain) << first_error(fine);
  EXPECT_EQ(fine.domain->predicates[2].stratum, 1);
}

TEST(Derived, UnknownPredicatesAndBadHeadsAreNamed) {
  const std::string p = "(define (problem c) (:domain x) (:init) (:goal (base)))\n";
  const auto with_rule = [&](const std::string& rule) {
    return load_pair("(define (domain x) (:requirements :derived-predicates)\n (:predicates (pd ?a) (base))\n " + rule +
                         "\n (:action go :parameters () :precondition (base) :effect (base)))\n",
                     p);
  };
  EXPECT_EQ(first_error(with_rule("(:derived (nope ?a) (base))")),
            "d.pddl:3:13: unknown predicate 'nope' in :derived: a derived predicate is declared in :predicates");
  EXPECT_NE(first_error(with_rule("(:derived (pd ?a) (bsae))")).find("d.pddl:3:21: unknown predicate 'bsae'"),
            std::string::npos);
  EXPECT_NE(first_error(with_rule("(:derived (pd ?a ?b) (base))")).find("wrong arity"), std::string::npos);
  EXPECT_NE(first_error(with_rule("(:derived (pd ?a) (base) (base))")).find("takes a predicate with its variables"),
            std::string::npos);
}

// ----- semantics ----------------------------------------------------------------------------

TEST(Derived, StatesHoldTheLeastFixpointAfterEveryChange) {
  const Grounded g = ground_pair("reach-domain.pddl", "reach-problem.pddl");
  EXPECT_FALSE(g.axioms.empty());
  State s = initial_state(g);
  EXPECT_TRUE(s.test(bt::to_index(literal(g, "reachable(n1)"))));
  EXPECT_FALSE(s.test(bt::to_index(literal(g, "reachable(n2)"))));
  EXPECT_TRUE(s.test(bt::to_index(literal(g, "cut-off(n4)"))));
  apply(g, action(g, "open-edge(n1,n2)"), s);
  apply(g, action(g, "open-edge(n2,n3)"), s);
  EXPECT_TRUE(s.test(bt::to_index(literal(g, "reachable(n3)"))));
  EXPECT_FALSE(s.test(bt::to_index(literal(g, "cut-off(n3)"))));
  EXPECT_FALSE(applicable(g, action(g, "seal(n3)"), s));
  EXPECT_TRUE(applicable(g, action(g, "seal(n4)"), s));
  apply(g, action(g, "open-edge(n3,n4)"), s);
  EXPECT_TRUE(s.test(bt::to_index(literal(g, "reachable(n4)"))));
  EXPECT_FALSE(goal_holds(g, s));  // n3 was not sealed while cut off
}

// A rule whose exists variable a static atom names under a forall (optical-telegraphs' blocked):
// with the variable as a hidden parameter the forall over 14 transitions is 2^14 disjuncts; as
// the disjunction over the states, init decides trans and each state is one conjunct.
TEST(Derived, ExistsNamedByStaticAtomsUnderForallCollapsesByInit) {
  std::string transitions, trans;
  for (int i = 1; i <= 14; ++i) {
    transitions += " t" + std::to_string(i);
    trans += " (trans s1 t" + std::to_string(i) + ")";
  }
  const std::string domain =
      "(define (domain tel) (:requirements :adl :derived-predicates) (:types proc st tr)\n"
      "(:predicates (at ?p - proc ?s - st) (trans ?s - st ?t - tr) (bt ?p - proc ?t - tr) (blocked ?p - proc))\n"
      "(:derived (blocked ?p - proc) (exists (?s - st) (and (at ?p ?s)\n"
      "  (forall (?t - tr) (or (not (trans ?s ?t)) (bt ?p ?t))))))\n"
      "(:action move :parameters (?p - proc ?a ?b - st) :precondition (at ?p ?a)\n"
      "  :effect (and (not (at ?p ?a)) (at ?p ?b)))\n"
      "(:action block :parameters (?p - proc ?t - tr) :precondition (not (bt ?p ?t)) :effect (bt ?p ?t)))\n";
  const std::string problem = "(define (problem p) (:domain tel) (:objects p1 - proc s1 s2 - st" + transitions +
                              " - tr)\n(:init (at p1 s1)" + trans + " (trans s2 t1))\n(:goal (blocked p1)))\n";
  const LoadResult r = load_pair(domain, problem);
  ASSERT_TRUE(r.domain) << first_error(r);
  const GroundResult gr = ground(*r.domain);
  ASSERT_TRUE(gr.grounded);
  const Grounded& g = *gr.grounded;
  const auto blocked = bt::to_index(literal(g, "blocked(p1)"));
  State s = initial_state(g);
  EXPECT_FALSE(s.test(blocked));
  apply(g, action(g, "block(p1,t1)"), s);
  EXPECT_FALSE(s.test(blocked));  // in s1 every transition must be blocked
  apply(g, action(g, "move(p1,s1,s2)"), s);
  EXPECT_TRUE(s.test(blocked));  // s2 has only t1
  apply(g, action(g, "move(p1,s2,s1)"), s);
  EXPECT_FALSE(s.test(blocked));
}

TEST(Derived, WorldsEvaluateDerivedConditionsAndRecomputeOnSetState) {
  const Grounded g = ground_pair("reach-domain.pddl", "reach-problem.pddl");
  StripsWorld w(g);
  const LiteralId r2 = literal(g, "reachable(n2)"), cut2 = literal(g, "cut-off(n2)");
  EXPECT_FALSE(w.evaluate(r2));
  EXPECT_TRUE(w.evaluate(cut2));
  EXPECT_EQ(w.start(action(g, "open-edge(n1,n2)")), bt::Status::Running);
  w.advance();
  EXPECT_TRUE(w.evaluate(r2));
  EXPECT_FALSE(w.evaluate(cut2));
  // A state set from outside gets its derived atoms from its basic ones, whatever it said.
  State s = initial_state(g);
  s.set(bt::to_index(literal(g, "reachable(n4)")));
  w.set_state(s);
  EXPECT_FALSE(w.evaluate(literal(g, "reachable(n4)")));
  EXPECT_TRUE(w.evaluate(literal(g, "cut-off(n4)")));
}

TEST(Derived, TransitiveAboveOverOn) {
  const Grounded g = ground_pair("tower-domain.pddl", "tower-problem.pddl");
  State s = initial_state(g);
  EXPECT_TRUE(s.test(bt::to_index(literal(g, "above(c,a)"))));
  for (const char* a : {"pickup(b)", "stack(b,d)", "unstack(c,a)", "putdown(c)", "pickup(a)", "stack(a,b)"}) {
    ASSERT_TRUE(applicable(g, action(g, a), s)) << a;
    apply(g, action(g, a), s);
  }
  EXPECT_TRUE(s.test(bt::to_index(literal(g, "above(a,d)"))));
  EXPECT_FALSE(s.test(bt::to_index(literal(g, "above(c,a)"))));
  EXPECT_FALSE(goal_holds(g, s));
  apply(g, action(g, "pickup(c)"), s);
  apply(g, action(g, "stack(c,a)"), s);
  EXPECT_TRUE(s.test(bt::to_index(literal(g, "above(c,d)"))));
  EXPECT_TRUE(goal_holds(g, s));
}

// ----- random tasks against the interpreter -------------------------------------------------

// Random rules over basic predicates pp (obj), rr (obj obj), ss () and derived predicates dd
// (stratum 0, recursive through rr), ee (negates dd), ff (0-ary, negates ee); objects a b c d.
class RuleGen {
 public:
  explicit RuleGen(unsigned seed) : rng_(seed) {}
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::string obj(const std::vector<std::string>& vars) {
    std::vector<std::string> c = vars;
    c.insert(c.end(), {"a", "b"});
    return c[bt::to_index(pick(static_cast<int>(c.size())))];
  }
  // A condition over the basic predicates and the derived ones of `level` (0: none).
  std::string cond(int depth, std::vector<std::string> vars, int level, bool positive_dd_only = false) {
    const int k = depth <= 0 ? pick(4) : pick(8);
    switch (k) {
      case 0: return "(pp " + obj(vars) + ")";
      case 1: return "(rr " + obj(vars) + " " + obj(vars) + ")";
      case 2: return pick(3) == 0 ? "(ss)" : "(not (pp " + obj(vars) + "))";
      case 3:
        if (level >= 1) return "(dd " + obj(vars) + ")";
        return "(rr " + obj(vars) + " " + obj(vars) + ")";
      case 4: {
        if (level >= 2 && !positive_dd_only) return pick(2) ? "(not (dd " + obj(vars) + "))" : "(ee " + obj(vars) + ")";
        if (level >= 3) return pick(2) ? "(ff)" : "(not (ff))";
        return "(and " + cond(depth - 1, vars, level, positive_dd_only) + " " +
               cond(depth - 1, vars, level, positive_dd_only) + ")";
      }
      case 5:
        return "(or " + cond(depth - 1, vars, level, positive_dd_only) + " " +
               cond(depth - 1, vars, level, positive_dd_only) + ")";
      case 6: {
        const std::string v = "?q" + std::to_string(next_++);
        vars.push_back(v);
        return "(exists (" + v + " - obj) " + cond(depth - 1, vars, level, positive_dd_only) + ")";
      }
      default: {
        if (positive_dd_only) return cond(depth - 1, vars, level, positive_dd_only);
        const std::string v = "?q" + std::to_string(next_++);
        vars.push_back(v);
        return "(forall (" + v + " - obj) " + cond(depth - 1, vars, level, positive_dd_only) + ")";
      }
    }
  }
  std::string domain() {
    // dd recursive: its body may use dd positively only (and no forall over it).
    const std::string dd1 = cond(2, {"?x"}, 0), dd2 = "(and (rr ?x ?y) " + cond(1, {"?x", "?y"}, 1, true) + ")";
    return "(define (domain rnd) (:requirements :adl :derived-predicates)\n"
           " (:types obj)\n (:constants a b - obj)\n"
           " (:predicates (pp ?x - obj) (rr ?x ?y - obj) (ss) (dd ?x - obj) (ee ?x - obj) (ff))\n"
           " (:derived (dd ?x - obj) (or " +
           dd1 + " (exists (?y - obj) (and " + dd2 +
           " (dd ?y)))))\n"
           " (:derived (ee ?x - obj) " +
           cond(2, {"?x"}, 2) +
           ")\n"
           " (:derived (ff) " +
           cond(2, {}, 2) +
           ")\n"
           " (:action act :parameters (?x - obj)\n  :precondition " +
           cond(2, {"?x"}, 3) +
           "\n  :effect (and (pp ?x) (not (rr ?x a))))\n"
           " (:action act2 :parameters (?x ?y - obj)\n  :precondition " +
           cond(1, {"?x", "?y"}, 3) +
           "\n  :effect (and (rr ?x ?y) (not (pp ?y)) (when (ss) (not (ss)))))\n"
           " (:action act3 :parameters ()\n  :precondition " +
           cond(1, {}, 3) + "\n  :effect (ss)))\n";
  }
  std::string problem() {
    std::string init;
    for (const std::string& atom : basic_atoms())
      if (pick(2)) init += " (" + atom + ")";
    return "(define (problem rp) (:domain rnd) (:objects c d - obj)\n (:init" + init + ")\n (:goal " + cond(1, {}, 3) +
           "))\n";
  }
  static std::vector<std::string> basic_atoms() {
    const std::vector<std::string> o = {"a", "b", "c", "d"};
    std::vector<std::string> out;
    for (const auto& x : o) out.push_back("pp " + x);
    for (const auto& x : o)
      for (const auto& y : o) out.push_back("rr " + x + " " + y);
    out.push_back("ss");
    return out;
  }

 private:
  std::mt19937 rng_;
  int next_ = 0;
};

std::string atom_text(const Domain& d, const Atom& a) {
  std::string out = d.predicate(a.predicate).name;
  for (ObjectId o : a.args) out += " " + d.object(o).name;
  return out;
}

// Every atom btforge's state holds (derived ones included), as the interpreter names them.
std::set<std::string> atoms_of(const Grounded& g, const State& st) {
  std::set<std::string> s;
  for (std::size_t l = 0; l < g.literals.size(); ++l) {
    const Atom& a = g.literals[l];
    if (g.domain->predicate(a.predicate).name.rfind("goal-reached", 0) == 0) continue;
    if (!a.negated && st.test(l)) s.insert(atom_text(*g.domain, a));
  }
  return s;
}

TEST(DerivedProperty, GroundRulesAndActionsMatchPddlSemanticsInRandomStates) {
  int tasks = 0, states = 0, transitions = 0, derived_true = 0;
  for (unsigned seed = 1; seed <= 80; ++seed) {
    RuleGen gen(seed);
    const std::string domain = gen.domain(), problem = gen.problem();
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + domain + problem);
    const LoadResult loaded = load_pddl_text(domain, "d.pddl", problem, "p.pddl");
    ASSERT_TRUE(loaded.domain) << first_error(loaded);
    GroundLimits limits;
    limits.reachable_only = false;
    limits.max_effect_variants = 1 << 16;
    const GroundResult gr = ground(*loaded.domain, limits);
    ASSERT_TRUE(gr.grounded) << (gr.diagnostics.empty() ? "" : gr.diagnostics[0].message);
    const Grounded& g = *gr.grounded;
    const test::PddlSemantics sem(domain, problem);
    ++tasks;
    for (int k = 0; k < 25; ++k) {
      std::set<std::string> basic;
      for (const std::string& atom : RuleGen::basic_atoms())
        if (gen.pick(2)) basic.insert(atom);
      const test::PddlSemantics::State s = sem.closed(basic);
      State st(g.literal_count());
      for (std::size_t l = 0; l < g.literals.size(); ++l) {
        const Atom& a = g.literals[l];
        if (g.domain->predicate(a.predicate).derived) continue;
        if ((basic.count(atom_text(*g.domain, a)) > 0) != a.negated) st.set(l);
      }
      evaluate_axioms(g, st);
      ASSERT_EQ(atoms_of(g, st), s) << "derived atoms, state #" << k;
      for (std::size_t l = 0; l < g.literals.size(); ++l)
        if (g.complement[l] >= 0) {
          ASSERT_NE(st.test(l), st.test(bt::to_index(g.complement[l]))) << g.literal_names[l];
        }
      const std::set<Transition> expected = interpreter_successors(sem, s);
      const std::set<Transition> got = btforge_successors(g, st, [&](const State& next) { return atoms_of(g, next); });
      ASSERT_EQ(expected, got) << "state #" << k;
      bool goal = true;
      for (LiteralId l : g.goal) goal = goal && st.test(bt::to_index(l));
      ASSERT_EQ(sem.goal_holds(s), goal) << "goal, state #" << k;
      ASSERT_EQ(goal_holds(g, st), sem.goal_holds(s)) << "goal_holds, state #" << k;
      for (const std::string& x : s) derived_true += x.rfind("dd", 0) == 0 || x.rfind("ee", 0) == 0 || x == "ff";
      ++states;
      transitions += static_cast<int>(expected.size());
    }
  }
  EXPECT_EQ(tasks, 80);
  EXPECT_GT(transitions, states);
  EXPECT_GT(derived_true, states);
}

}  // namespace
}  // namespace btforge::model
