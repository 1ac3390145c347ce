// ADL in PDDL (docs/ARCHITECTURE.md, "ADL"): random small tasks whose compiled ground actions
// must behave, in random states, exactly as PDDL's semantics says (tests/model/pddl_semantics.hpp
// evaluates the text directly), and one test per construct and per refusal.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "btforge/model/axioms.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/state.hpp"
#include "btforge/model/strips_world.hpp"
#include "tests/model/adl_generator.hpp"
#include "tests/model/pddl_semantics.hpp"
#include "tests/model/against_interpreter.hpp"

namespace btforge::model {
namespace {

using test::AdlGenerator;
using test::PddlSemantics;

std::string atom_text(const Domain& d, const Atom& a) {
  std::string out = d.predicate(a.predicate).name;
  for (ObjectId o : a.args) out += " " + d.object(o).name;
  return out;
}

State to_state(const Grounded& g, const PddlSemantics::State& s) {
  State st(g.literal_count());
  for (std::size_t l = 0; l < g.literals.size(); ++l) {
    bool in = s.count(atom_text(*g.domain, g.literals[l])) > 0;
    // The atom a goal that asks for nothing compiles to (btforge/model/goal_checks.hpp,
    // hold_empty_goal) is in init and no action changes it: it holds in every state.
    if (g.domain->predicate(g.literals[l].predicate).name.rfind("goal-reached", 0) == 0 &&
        std::find(g.init.begin(), g.init.end(), static_cast<LiteralId>(l)) != g.init.end())
      in = !g.literals[l].negated;
    if (in != g.literals[l].negated) st.set(l);
  }
  // A compiled goal's atom is derived: recomputed from the formula, as every state of btforge's.
  evaluate_axioms(g, st);
  return st;
}

PddlSemantics::State from_state(const Grounded& g, const State& st) {
  PddlSemantics::State s;
  for (std::size_t l = 0; l < g.literals.size(); ++l) {
    const Atom& a = g.literals[l];
    if (g.domain->predicate(a.predicate).name.rfind("goal-reached", 0) == 0) continue;
    if (!a.negated && st.test(l)) s.insert(atom_text(*g.domain, a));
  }
  return s;
}

// Negated literals stay the complements of their atoms.
bool complements_agree(const Grounded& g, const State& st) {
  for (std::size_t l = 0; l < g.literals.size(); ++l)
    if (g.complement[l] >= 0 && st.test(l) == st.test(bt::to_index(g.complement[l]))) return false;
  return true;
}

// `max_variants` as GroundLimits::max_effect_variants: large, every action is split into
// variants; 0, every conditional effect stays native (model::apply_effects); a few, both kinds
// in one task. Returns the ground actions with native conditional effects seen.
int check_against_interpreter(std::size_t max_variants) {
  int tasks = 0, states = 0, transitions = 0, conditional = 0, native = 0;
  for (unsigned seed = 1; seed <= 150; ++seed) {
    AdlGenerator gen(seed);
    const std::string domain = gen.domain(), problem = gen.accepted_problem(domain);
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + domain + problem);
    const LoadResult loaded = load_pddl_text(domain, "d.pddl", problem, "p.pddl");
    EXPECT_TRUE(loaded.domain) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics[0].message);
    if (!loaded.domain) return -1;
    GroundLimits limits;
    limits.reachable_only = false;
    limits.max_effect_variants = max_variants;
    const GroundResult gr = ground(*loaded.domain, limits);
    EXPECT_TRUE(gr.grounded) << (gr.diagnostics.empty() ? "" : gr.diagnostics[0].message);
    if (!gr.grounded) return -1;
    const Grounded& g = *gr.grounded;
    const PddlSemantics sem(domain, problem);
    ++tasks;
    for (const GroundAction& a : g.actions) native += !a.conditional.empty();
    for (const auto& a : loaded.domain->actions) conditional += !a.conditional.empty();
    // States in which a predicate no effect changes differs from init are unreachable, and the
    // compilation may decide conditions on it from init: keep those at their init values.
    std::set<std::string> fluent;
    for (const auto& a : loaded.domain->actions) {
      std::vector<const std::vector<LiteralTemplate>*> lists = {&a.add, &a.del};
      for (const auto& ce : a.conditional) lists.insert(lists.end(), {&ce.add, &ce.del});
      for (const auto* list : lists)
        for (const auto& l : *list) fluent.insert(loaded.domain->predicate(l.predicate).name);
    }
    for (int k = 0; k < 40; ++k) {
      PddlSemantics::State s;
      for (const std::string& atom : AdlGenerator::all_atoms())
        if (fluent.count(atom.substr(0, atom.find(' '))) ? gen.pick(2) == 1 : sem.init().count(atom) > 0)
          s.insert(atom);
      const std::set<Transition> expected = interpreter_successors(sem, s);
      const State st = to_state(g, s);
      const std::set<Transition> got = btforge_successors(g, st, [&](const State& next) {
        EXPECT_TRUE(complements_agree(g, next));
        return from_state(g, next);
      });
      EXPECT_EQ(expected, got) << "state #" << k;
      if (expected != got) return -1;
      bool goal = true;
      for (LiteralId l : g.goal) goal = goal && st.test(bt::to_index(l));
      EXPECT_EQ(sem.goal_holds(s), goal) << "goal, state #" << k;
      ++states;
      transitions += static_cast<int>(expected.size());
    }
  }
  EXPECT_EQ(tasks, 150);
  // The generator must exercise what it is for: conditional effects, and states where actions apply.
  EXPECT_GT(conditional, 60);
  EXPECT_GT(transitions, states);
  return native;
}

TEST(AdlProperty, CompiledActionsMatchPddlSemanticsInRandomStates) { EXPECT_EQ(check_against_interpreter(1 << 16), 0); }

// Conditional effects kept native (docs/ARCHITECTURE.md, "Conditional effects kept native"):
// conditions on the state before, deletes before adds, negations following their atoms.
TEST(AdlProperty, NativeConditionalEffectsMatchPddlSemanticsInRandomStates) {
  EXPECT_GT(check_against_interpreter(0), 100);
}

// A cap of 2: actions with one undecided condition split, the others stay native, in one task.
TEST(AdlProperty, VariantsAndNativeEffectsMixedMatchPddlSemantics) { EXPECT_GT(check_against_interpreter(2), 20); }

// ----- constructs ---------------------------------------------------------------------------

const char* kProblem =
    "(define (problem p) (:domain d) (:objects r1 r2 - room)\n"
    "(:init (at a r1) (at b r1) (robot r1) (in c))\n(:goal (at a r2)))\n";

std::string domain_with(const std::string& action, const std::string& extra_pred = "") {
  return "(define (domain d) (:requirements :adl)\n"
         "(:types ball room)\n(:constants a b c - ball)\n"
         "(:predicates (at ?b - ball ?r - room) (robot ?r - room) (in ?b - ball) (heavy ?b - ball)" +
         extra_pred +
         ")\n"
         "(:action " +
         action + ")\n";
}

LoadResult load(const std::string& domain, const std::string& problem = kProblem) {
  return load_pddl_text(domain, "d.pddl", problem, "p.pddl");
}

std::string first_error(const LoadResult& r) {
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error)
      return std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) + ": " + d.message;
  return "";
}

TEST(Adl, ForallWhenBecomesOneConditionalEffectPerObject) {
  const auto r = load(domain_with(
      "move :parameters (?f ?t - room) :precondition (robot ?f)\n"
      ":effect (and (robot ?t) (not (robot ?f)) (forall (?b - ball) (when (in ?b) (and (at ?b ?t) (not (at ?b "
      "?f)))))))\n(:action drop :parameters (?b - ball) :effect (not (in ?b)))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  ASSERT_EQ(r.domain->actions.size(), 2u);
  EXPECT_EQ(r.domain->actions[0].conditional.size(), 3u);  // a, b, c
  EXPECT_FALSE(r.domain->actions[0].conditional[0].condition[0].args[0].is_param);
}

TEST(Adl, StaticGroundConditionsAreDecidedWhileReading) {
  // in is static (only c): the loop leaves one unconditional effect, at(c, ?t).
  const auto r =
      load(domain_with("move :parameters (?f ?t - room) :precondition (robot ?f)\n"
                       ":effect (and (robot ?t) (not (robot ?f)) (forall (?b - ball) (when (in ?b) (at ?b ?t)))))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  EXPECT_TRUE(r.domain->actions[0].conditional.empty());
  EXPECT_EQ(r.domain->actions[0].add.size(), 2u);
}

TEST(Adl, OverflowingNormalFormIsSplitOnParametersOfStaticAtoms) {
  // Lifted, the forall is a conjunction of 13 disjunctions (balls a, b, c, o0-o9): 2^13
  // disjuncts, over the cap. near is static, so one template per room ?f lets init decide it.
  std::string objects;
  for (int i = 0; i < 10; ++i) objects += " o" + std::to_string(i);
  const std::string problem = "(define (problem p) (:domain d) (:objects" + objects +
                              " - ball r1 r2 - room) (:init (robot r1) (near o1 r1) (near o2 r2) (near o3 r2))"
                              " (:goal (robot r2)))";
  const auto r = load(domain_with("go :parameters (?f ?t - room)\n"
                                  ":precondition (and (robot ?f) (forall (?b - ball) (imply (near ?b ?f) (at ?b ?t))))"
                                  "\n:effect (and (robot ?t) (not (robot ?f)) (at a ?t)))",
                                  " (near ?b - ball ?r - room)"),
                      problem);
  ASSERT_TRUE(r.domain) << first_error(r);
  ASSERT_EQ(r.domain->actions.size(), 2u) << (r.diagnostics.empty() ? "" : r.diagnostics[0].message);
  EXPECT_EQ(r.domain->actions[0].pre.size(), 2u);  // robot(?f), at(o1, ?t)
  EXPECT_EQ(r.domain->actions[1].pre.size(), 3u);  // robot(?f), at(o2, ?t), at(o3, ?t)
  ASSERT_EQ(r.domain->actions[0].constraints.size(), 1u);
  EXPECT_TRUE(ground(*r.domain).grounded);
}

TEST(Adl, StaticConditionDecidedFromInitAndImpliedConditionDropped) {
  // in(c) is static (true only for c): the ball loop leaves one unconditional effect; robot(?f)
  // in a condition is implied by the precondition.
  const auto r = load(domain_with(
      "move :parameters (?f ?t - room) :precondition (robot ?f)\n"
      ":effect (and (robot ?t) (not (robot ?f)) (forall (?b - ball) (when (and (in ?b) (robot ?f)) (at ?b ?t)))))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  const GroundResult g = ground(*r.domain);
  ASSERT_TRUE(g.grounded);
  for (const auto& ga : g.grounded->actions) EXPECT_EQ(ga.name.find('.'), std::string::npos) << ga.name;
  EXPECT_EQ(g.grounded->action_count(), 4u);  // (r1 r1) (r1 r2) (r2 r1) (r2 r2), no variants
}

TEST(Adl, FluentConditionSplitsIntoVariantsWithUniqueLeafNames) {
  const auto r =
      load(domain_with("move :parameters (?f ?t - room) :precondition (robot ?f)\n"
                       ":effect (and (robot ?t) (not (robot ?f)) (when (at a ?f) (and (at a ?t) (not (at a ?f))))))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  const GroundResult g = ground(*r.domain);
  ASSERT_TRUE(g.grounded);
  std::set<std::string> names;
  for (const auto& ga : g.grounded->actions) names.insert(ga.name);
  EXPECT_EQ(names.size(), g.grounded->action_count());
  EXPECT_TRUE(names.count("move(r1,r2)"));
  EXPECT_TRUE(names.count("move.2(r1,r2)"));
}

TEST(Adl, PastTheVariantCapConditionalEffectsStayNative) {
  std::string objects;
  for (int i = 0; i < 6; ++i) objects += " o" + std::to_string(i);
  const std::string problem = "(define (problem p) (:domain d) (:objects" + objects +
                              " - ball r1 - room) (:init (robot r1)) (:goal (robot r1)))";
  const auto r =
      load(domain_with("flip :parameters (?r - room) :effect (forall (?b - ball) (when (in ?b) (and (heavy ?b) "
                       "(not (in ?b))))))",
                       ""),
           problem);
  ASSERT_TRUE(r.domain) << first_error(r);
  // in is fluent here (flip deletes it; with heavy added the effect is no no-op where the
  // condition fails): 9 balls (a, b, c and o0-o5) are 9 independent
  // conditions, 512 variants.
  GroundLimits limits;
  const GroundResult g = ground(*r.domain, limits);
  ASSERT_TRUE(g.grounded) << (g.diagnostics.empty() ? "" : g.diagnostics[0].message);
  // Past the cap, flip(r1) is one action that keeps its 9 conditional effects.
  std::size_t flips = 0;
  for (const GroundAction& a : g.grounded->actions)
    if (a.name == "flip(r1)") {
      ++flips;
      EXPECT_EQ(a.conditional.size(), 9u);
    }
  EXPECT_EQ(flips, 1u);
  limits.max_effect_variants = 512;
  const GroundResult split = ground(*r.domain, limits);
  ASSERT_TRUE(split.grounded);
  for (const GroundAction& a : split.grounded->actions) EXPECT_TRUE(a.conditional.empty()) << a.name;
}

TEST(Adl, ExistsBecomesHiddenParameters) {
  const auto r =
      load(domain_with("go :parameters (?t - room) :precondition (exists (?b - ball) (at ?b ?t))\n"
                       ":effect (robot ?t))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  const ActionTemplate& a = r.domain->actions[0];
  EXPECT_EQ(a.param_names.size(), 2u);
  EXPECT_EQ(a.shown_params, 1);
  EXPECT_EQ(a.shown_count(), 1u);
}

TEST(Adl, DisjunctionGivesOneTemplatePerDisjunctSharingTheName) {
  const auto r =
      load(domain_with("go :parameters (?t - room) :precondition (or (robot ?t) (imply (in a) (in "
                       "b)))\n:effect (and (robot ?t) (not (in c))))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  // in is fluent (go deletes in(c)), so init decides nothing: robot(t) | !in(a) | in(b).
  ASSERT_EQ(r.domain->actions.size(), 3u);
  for (const auto& a : r.domain->actions) EXPECT_EQ(a.name, "go");
  EXPECT_TRUE(r.domain->actions[1].pre[0].negated);
}

TEST(Adl, NegatedForallIsAnExistsOfTheNegation) {
  const auto r =
      load(domain_with("go :parameters (?t - room) :precondition (not (forall (?b - ball) (in ?b)))\n"
                       ":effect (robot ?t))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  ASSERT_EQ(r.domain->actions.size(), 1u);
  ASSERT_EQ(r.domain->actions[0].pre.size(), 1u);
  EXPECT_TRUE(r.domain->actions[0].pre[0].negated);
  EXPECT_EQ(r.domain->actions[0].shown_params, 1);
}

TEST(Adl, EqualityInADisjunctIsAConstraint) {
  const auto r =
      load(domain_with("go :parameters (?f ?t - room) :precondition (or (= ?f ?t) (robot ?f))\n"
                       ":effect (robot ?t))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  ASSERT_EQ(r.domain->actions.size(), 2u);
  ASSERT_EQ(r.domain->actions[0].constraints.size(), 1u);
  EXPECT_TRUE(r.domain->actions[0].constraints[0].equal);
}

TEST(Adl, GoalWithExistsBecomesADerivedAtom) {
  const std::string problem =
      "(define (problem p) (:domain d) (:objects r1 r2 - room)\n"
      "(:init (at a r1)) (:goal (exists (?b - ball) (at ?b r2))))";
  const auto r = load(domain_with("go :parameters (?t - room) :effect (robot ?t))"), problem);
  ASSERT_TRUE(r.domain) << first_error(r);
  const ActionTemplate& rule = r.domain->actions.back();
  EXPECT_TRUE(rule.auxiliary);
  EXPECT_TRUE(rule.axiom);  // a rule of the goal atom, no action a plan or a tree could hold
  ASSERT_EQ(r.domain->goal.size(), 1u);
  EXPECT_EQ(r.domain->predicate(r.domain->goal[0].predicate).name, "goal-reached");
  EXPECT_TRUE(r.domain->predicate(r.domain->goal[0].predicate).derived);
  const auto gr = ground(*r.domain);
  ASSERT_TRUE(gr.grounded);
  for (const GroundAction& a : gr.grounded->actions)
    EXPECT_FALSE(gr.grounded->domain->action(a.template_index).auxiliary);
}

// Messages name an action's exists witnesses as the file names the variables, after the shown
// arguments, not as extra arguments (the ground name keeps them all, to tell variants apart).
TEST(Adl, ActionTextNamesHiddenParametersByTheirVariables) {
  const auto r =
      load(domain_with("go :parameters (?f ?t - room) :precondition (and (robot ?f) (exists (?x - ball) "
                       "(at ?x ?t))) :effect (robot ?t))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  const auto gr = ground(*r.domain);
  ASSERT_TRUE(gr.grounded);
  const Grounded& g = *gr.grounded;
  bool seen = false;
  for (ActionId a = 0; a < static_cast<ActionId>(g.action_count()); ++a) {
    if (g.action(a).name != "go(r1,r1,b)") continue;
    EXPECT_EQ(g.action_text(a), "go(r1,r1) with ?x = b");
    seen = true;
  }
  EXPECT_TRUE(seen);
}

TEST(Adl, ForallGoalIsAPlainConjunction) {
  const std::string problem =
      "(define (problem p) (:domain d) (:objects r1 r2 - room)\n"
      "(:init (at a r1)) (:goal (forall (?b - ball) (at ?b r2))))";
  const auto r = load(domain_with("go :parameters (?t - room ?b - ball) :effect (at ?b ?t))"), problem);
  ASSERT_TRUE(r.domain) << first_error(r);
  EXPECT_EQ(r.domain->goal.size(), 3u);  // a, b, c
  EXPECT_FALSE(r.domain->actions.back().auxiliary);
}

TEST(Adl, ErrorsInsideFormulasNameTheirToken) {
  // Line 4 is the action's line: "(:action go :parameters ..."
  auto r =
      load(domain_with("go :parameters (?t - room) :precondition (forall (?b - ball) (att ?b ?t))\n"
                       ":effect (robot ?t))"));
  EXPECT_EQ(first_error(r).substr(0, 5), "5:72:") << first_error(r);
  EXPECT_NE(first_error(r).find("unknown predicate 'att'"), std::string::npos);
  r =
      load(domain_with("go :parameters (?t - room) :precondition (exists (?b - bal) (at ?b ?t))\n"
                       ":effect (robot ?t))"));
  EXPECT_NE(first_error(r).find("unknown type 'bal'"), std::string::npos) << first_error(r);
  r = load(domain_with("go :parameters (?t - room) :precondition (imply (robot ?t))\n:effect (robot ?t))"));
  EXPECT_EQ(first_error(r), "5:52: 'imply' takes two conditions, e.g. (imply (locked ?d) (have-key))");
  r = load(domain_with("go :parameters (?t - room) :precondition (or (robot ?t) (robot ?b))\n:effect (robot ?t))"));
  EXPECT_NE(first_error(r).find("unknown variable '?b' in action 'go'"), std::string::npos) << first_error(r);
  r = load(domain_with("go :parameters (?t - room)\n:effect (forall (?b - ball) (when (in ?x) (robot ?t))))"));
  EXPECT_EQ(first_error(r).substr(0, 5), "6:39:") << first_error(r);
  // The quantified variable is out of scope after its forall.
  r =
      load(domain_with("go :parameters (?t - room) :precondition (and (exists (?b - ball) (in ?b)) (in ?b))\n"
                       ":effect (robot ?t))"));
  EXPECT_NE(first_error(r).find("unknown variable '?b'"), std::string::npos) << first_error(r);
}

TEST(Adl, RequirementsAcceptedAndTheRestStillRefusedByName) {
  for (const char* req : {":adl", ":conditional-effects", ":quantified-preconditions", ":universal-preconditions",
                          ":existential-preconditions", ":disjunctive-preconditions", ":derived-predicates"}) {
    std::string d = domain_with("go :parameters (?t - room) :effect (robot ?t))");
    d.replace(d.find(":adl"), 4, req);
    EXPECT_TRUE(load(d).domain) << req;
  }
  std::string d = domain_with("go :parameters (?t - room) :effect (robot ?t))");
  d.replace(d.find(":adl"), 4, ":durative-actions");
  EXPECT_NE(first_error(load(d)).find("durative actions"), std::string::npos);
  d = domain_with("go :parameters (?t - room) :effect (forall (?b - ball) (increase (fuel) 1)))");
  // Undeclared, fuel is named as unknown (a typo of total-cost reads the same way); a declared
  // function increased is refused as numeric fluents in tests/model/pddl_test.cpp.
  EXPECT_NE(first_error(load(d)).find("unknown function 'fuel'"), std::string::npos) << first_error(load(d));
}

TEST(Adl, UnsatisfiablePreconditionDropsTheActionWithAWarning) {
  const auto r =
      load(domain_with("go :parameters (?t - room) :precondition (and (robot ?t) (not (robot ?t)) (or "
                       "(in a)))\n:effect (robot ?t))"));
  ASSERT_TRUE(r.domain) << first_error(r);
  EXPECT_TRUE(r.domain->actions.empty());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics[0].message.find("can never apply"), std::string::npos);
}

// ADL files beyond STRIPS (conditional effects, quantifiers, disjunctions, a disjunctive goal)
// load and ground.
TEST(Adl, FormerRefusalsLoad) {
  const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/tests/model/adl/";
  for (const char* f : {"adl", "conditional_effects", "disjunctive_pre", "exists_pre", "forall_pre", "when_effect"}) {
    const auto r = load_pddl_files(dir + f + ".pddl", dir + "good-problem.pddl");
    ASSERT_TRUE(r.domain) << f << ": " << first_error(r);
    EXPECT_TRUE(ground(*r.domain).grounded) << f;
  }
  const auto r = load_pddl_files(dir + "good-domain.pddl", dir + "problem_disjunctive_goal.pddl");
  ASSERT_TRUE(r.domain) << first_error(r);
  EXPECT_TRUE(r.domain->actions.back().auxiliary);
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

TEST(Adl, WhenLiteralDeleteLiteralNeedsNoVariant) {
  const auto r = load_pddl_text(
      "(define (domain d) (:requirements :adl) (:types ball)\n"
      "(:predicates (hot ?b - ball) (done))\n"
      "(:action cool :parameters () :effect (and (done) (forall (?b - ball) (when (hot ?b) (not (hot ?b)))))))",
      "d.pddl", "(define (problem p) (:domain d) (:objects a b c d e f g h i - ball) (:init (hot a)) (:goal (done)))",
      "p.pddl");
  ASSERT_TRUE(r.domain);
  const GroundResult g = ground(*r.domain);
  ASSERT_TRUE(g.grounded);
  EXPECT_EQ(g.grounded->action_count(), 1u);
}

TEST(Adl, YamlWhenWithForallIsConditionalPerObject) {
  const std::string yaml =
      "domain: bc\n"
      "types:\n  room: [home, office]\n  thing: [pen, dict]\n"
      "predicates:\n  at: [thing, room]\n  in: [thing]\n  case_at: [room]\n"
      "actions:\n"
      "  move:\n"
      "    params: {f: room, t: room}\n"
      "    pre: [case_at(f)]\n"
      "    add: [case_at(t)]\n"
      "    del: [case_at(f)]\n"
      "    when:\n"
      "      - forall: {x: thing}\n"
      "        if: [in(x)]\n"
      "        add: [at(x, t)]\n"
      "        del: [at(x, f)]\n"
      "  put_in:\n"
      "    params: {x: thing, r: room}\n"
      "    pre: [at(x, r), case_at(r), '!in(x)']\n"
      "    add: [in(x)]\n"
      "init: [case_at(home), at(pen, home), at(dict, home)]\n"
      "goal: [at(pen, office)]\n";
  const LoadResult r = load_domain_text(yaml, "bc.yaml");
  ASSERT_TRUE(r.domain) << (r.diagnostics.empty() ? "" : r.diagnostics[0].str());
  ASSERT_EQ(r.domain->actions[0].conditional.size(), 2u);
  EXPECT_FALSE(r.domain->actions[0].conditional[1].add[0].args[0].is_param);
  const GroundResult g = ground(*r.domain);
  ASSERT_TRUE(g.grounded);
  // move(home,office): in(pen) x in(dict): 4 variants.
  int variants = 0;
  for (const auto& a : g.grounded->actions)
    variants += a.args.size() == 2 && a.template_index == 0 && a.args[0] != a.args[1];
  EXPECT_EQ(variants, 8);
  std::string misspelt = yaml;
  misspelt.replace(misspelt.find("        if:"), 11, "        iff:");
  const auto bad = load_domain_text(misspelt, "bc.yaml");
  ASSERT_FALSE(bad.domain);
  EXPECT_NE(bad.diagnostics[0].message.find("unknown key 'iff'"), std::string::npos) << bad.diagnostics[0].message;
  EXPECT_EQ(bad.diagnostics[0].loc.line, 17);
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

// With literal pruning, a condition the exploration never reaches (heavy) stays a precondition
// of its variant, since its negation is reached and literals are kept with their complements
// (btforge/model/grounder/tables.cpp): exactly one variant of a ground action applies.
TEST(Adl, PrunedLiteralsKeepTheVariantsExclusive) {
  const auto r = load_pddl_text(
      "(define (domain d) (:requirements :adl) (:types ball room)\n"
      "(:predicates (robot ?r - room) (heavy ?b - ball) (at ?b - ball ?r - room))\n"
      "(:action move :parameters (?f ?t - room) :precondition (robot ?f)\n"
      " :effect (and (robot ?t) (not (robot ?f)) (forall (?b - ball) (when (heavy ?b) (at ?b ?t)))))\n"
      "(:action lighten :parameters (?b - ball) :effect (not (heavy ?b))))",
      "d.pddl",
      "(define (problem p) (:domain d) (:objects a b - ball r1 r2 - room) (:init (robot r1)) (:goal (robot r2)))",
      "p.pddl");
  ASSERT_TRUE(r.domain);
  GroundLimits limits;
  limits.keep_all_literals_up_to = 0;
  const GroundResult g = ground(*r.domain, limits);
  ASSERT_TRUE(g.grounded);
  const State init = initial_state(*g.grounded);
  std::set<std::vector<ObjectId>> seen;
  for (ActionId a = 0; a < static_cast<ActionId>(g.grounded->action_count()); ++a) {
    const GroundAction& ga = g.grounded->actions[bt::to_index(a)];
    if (ga.template_index != 0 || !applicable(*g.grounded, a, init)) continue;
    EXPECT_TRUE(seen.insert(ga.args).second) << ga.name;
  }
  EXPECT_EQ(seen.size(), 2u);  // move(r1,r1), move(r1,r2)
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

TEST(Adl, YamlQuantifiedPreconditions) {
  const std::string yaml =
      "domain: keys\n"
      "types:\n  door: [d1, d2]\n  key: [k1, k2]\n"
      "predicates:\n  holding: [key]\n  fits: [key, door]\n  open: [door]\n  closed_all: []\n"
      "actions:\n"
      "  unlock:\n"
      "    params: {d: door}\n"
      "    pre: [{exists: {k: key}, pre: [holding(k), fits(k, d)]}]\n"
      "    add: [open(d)]\n"
      "  pick:\n"
      "    params: {k: key}\n"
      "    pre: ['!holding(k)', {forall: {e: door}, pre: ['!open(e)']}]\n"
      "    add: [holding(k)]\n"
      "init: [fits(k1, d1), fits(k2, d2)]\n"
      "goal: [open(d1), open(d2)]\n";
  const LoadResult r = load_domain_text(yaml, "keys.yaml");
  ASSERT_TRUE(r.domain) << (r.diagnostics.empty() ? "" : r.diagnostics[0].str());
  const ActionTemplate& unlock = r.domain->actions[0];
  EXPECT_EQ(unlock.param_names.size(), 2u);
  EXPECT_EQ(unlock.shown_count(), 1u);
  EXPECT_EQ(r.domain->actions[1].pre.size(), 3u);  // !holding(k), !open(d1), !open(d2)
  const GroundResult g = ground(*r.domain);
  ASSERT_TRUE(g.grounded);
  // unlock(d1) binds k1 (fits), pick(k) needs every door closed.
  const State init = initial_state(*g.grounded);
  int applicable_now = 0;
  for (ActionId a = 0; a < static_cast<ActionId>(g.grounded->action_count()); ++a)
    applicable_now += applicable(*g.grounded, a, init);
  EXPECT_EQ(applicable_now, 2);  // pick(k1), pick(k2)
  const auto bad =
      load_domain_text(yaml.substr(0, yaml.find("    pre: [{exists")) +
                           "    pre: [{exists: {k: key}}]\n    add: [open(d)]\n" + "init: []\ngoal: [open(d1)]\n",
                       "keys.yaml");
  ASSERT_FALSE(bad.domain);
  bool found = false;
  for (const auto& d : bad.diagnostics)
    found = found || (d.severity == Severity::Error &&
                      d.message.find("is {forall: {b: ball}, pre: [...]}") != std::string::npos && d.loc.line == 13);
  EXPECT_TRUE(found) << bad.diagnostics.back().str();
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

// A compiled goal holds once its formula does: its atom is derived, with no action to run, and a
// tree that reaches the real goal counts as reaching it.
TEST(AdlGoal, CompiledGoalHoldsWhenItsFormulaHolds) {
  const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/tests/model/adl/";
  const LoadResult loaded = load_pddl_files(dir + "rooms-domain.pddl", dir + "rooms-p1.pddl");
  ASSERT_TRUE(loaded.domain);
  const GroundResult gr = ground(*loaded.domain);
  ASSERT_TRUE(gr.grounded);
  const Grounded& g = *gr.grounded;
  ASSERT_EQ(g.goal.size(), 1u);
  ASSERT_EQ(g.literal_name(g.goal[0]), "goal-reached");
  State s = initial_state(g);
  EXPECT_FALSE(goal_holds(g, s));
  const std::vector<LiteralId> unmet = unmet_goal_literals(g, s);
  ASSERT_FALSE(unmet.empty());
  for (LiteralId l : unmet) EXPECT_NE(g.literal_name(l), "goal-reached");
  for (const char* step : {"go.3(r1,r2)", "take(k1,r2)", "go(r2,r3)", "take(k2,r3)"}) {
    ActionId id = -1;
    for (ActionId a = 0; a < static_cast<ActionId>(g.action_count()); ++a)
      if (g.action(a).name == step) id = a;
    ASSERT_GE(id, 0) << step;
    ASSERT_TRUE(applicable(g, id, s)) << step;
    apply(g, id, s);
  }
  EXPECT_TRUE(s.test(bt::to_index(g.goal[0])));
  EXPECT_TRUE(goal_holds(g, s));
  EXPECT_TRUE(unmet_goal_literals(g, s).empty());
  StripsWorld world(g);
  world.reset();
  world.set_state(s);
  EXPECT_TRUE(world.goal_reached());
  EXPECT_TRUE(world.unmet_goals().empty());
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

// A toggle ("when l, delete l" beside "when not l, add l") flips l: the add may not become
// unconditional while another effect deletes l, or it undoes that delete.
TEST(AdlToggle, WhenNotLAddLStaysConditionalBesideADeleteOfL) {
  const std::string domain =
      "(define (domain switches) (:requirements :adl) (:types sw) (:predicates (on ?s - sw))\n"
      " (:action toggle-all :parameters ()\n"
      "  :effect (forall (?s - sw) (and (when (on ?s) (not (on ?s))) (when (not (on ?s)) (on ?s))))))\n";
  const std::string problem =
      "(define (problem t) (:domain switches) (:objects s1 s2 - sw) (:init (on s1))\n"
      " (:goal (and (not (on s1)) (on s2))))\n";
  const LoadResult loaded = load_pddl_text(domain, "d.pddl", problem, "p.pddl");
  ASSERT_TRUE(loaded.domain);
  const GroundResult gr = ground(*loaded.domain);
  ASSERT_TRUE(gr.grounded);
  const Grounded& g = *gr.grounded;
  State s = initial_state(g);
  int applied = 0;
  for (ActionId a = 0; a < static_cast<ActionId>(g.action_count()); ++a)
    if (applicable(g, a, s)) {
      State next = s;
      apply(g, a, next);
      EXPECT_TRUE(goal_holds(g, next)) << g.action(a).name;
      ++applied;
    }
  EXPECT_EQ(applied, 1);
}

}  // namespace
}  // namespace btforge::model
