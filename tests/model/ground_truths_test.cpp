// Conditions that hold or fail whatever the state: ground (in)equalities wherever they are
// written (btforge/model/goal_checks.hpp, decided_constraint), goals that ground to no literal,
// literals no action can change. Each decided once, the same way in PDDL and YAML.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "btforge/model/domain.hpp"
#include "btforge/model/goal_checks.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"

namespace btforge::model {
namespace {

// Lamps and a generator: `switch-on` needs power, which only `generator` gives.
std::string lamps_domain(const std::string& generator_pre) {
  return "(define (domain lamps) (:requirements :adl)\n"
         "(:types lamp) (:constants l1 l2 - lamp)\n"
         "(:predicates (power) (on ?l - lamp))\n"
         "(:action generator :parameters () :precondition " +
         generator_pre +
         "\n :effect (power))\n"
         "(:action switch-on :parameters (?l - lamp) :precondition (power) :effect (on ?l)))\n";
}
const char* kLampsProblem = "(define (problem p) (:domain lamps) (:init) (:goal (on l1)))\n";

std::string messages(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const Diagnostic& d : ds) out += d.str() + "\n";
  return out;
}

struct Loaded {
  LoadResult load;
  GroundResult ground;
  std::string all;  // every message, reading and grounding
};

Loaded load_and_ground(const std::string& domain, const std::string& problem) {
  Loaded out;
  out.load = load_pddl_text(domain, "d.pddl", problem, "p.pddl");
  out.all = messages(out.load.diagnostics);
  if (out.load.domain) {
    out.ground = ground(*out.load.domain);
    out.all += messages(out.ground.diagnostics);
  }
  return out;
}

Loaded load_and_ground_yaml(const std::string& text) {
  Loaded out;
  out.load = load_domain_text(text, "t.yaml");
  out.all = messages(out.load.diagnostics);
  if (out.load.domain) {
    out.ground = ground(*out.load.domain);
    out.all += messages(out.ground.diagnostics);
  }
  return out;
}

std::size_t ground_actions_named(const Grounded& g, const std::string& name) {
  return static_cast<std::size_t>(std::count_if(g.actions.begin(), g.actions.end(), [&](const GroundAction& a) {
    return g.domain->action(a.template_index).name == name;
  }));
}

// ----- H2: a ground (in)equality in a precondition ------------------------------------------

TEST(GroundEquality, FalseInAPlainPreconditionRulesTheActionOut) {
  for (const std::string pre :
       {"(= l1 l2)", "(and (not (power)) (= l1 l2))", "(not (= l1 l1))", "(and (not (power)) (not (= l2 l2)))"}) {
    const Loaded r = load_and_ground(lamps_domain(pre), kLampsProblem);
    ASSERT_TRUE(r.ground.grounded) << pre << "\n" << r.all;
    EXPECT_EQ(ground_actions_named(*r.ground.grounded, "generator"), 0u) << pre;
    EXPECT_NE(r.all.find("warning: action 'generator' can never apply: its precondition"), std::string::npos)
        << pre << "\n"
        << r.all;
  }
  const Loaded r = load_and_ground(lamps_domain("(= l1 l2)"), kLampsProblem);
  EXPECT_NE(r.all.find("d.pddl:4:50: warning: action 'generator' can never apply: its precondition (= l1 l2) is "
                       "false"),
            std::string::npos)
      << r.all;
}

TEST(GroundEquality, TrueInAPlainPreconditionIsDropped) {
  for (const std::string pre : {"(= l1 l1)", "(and (not (power)) (not (= l1 l2)))"}) {
    const Loaded r = load_and_ground(lamps_domain(pre), kLampsProblem);
    ASSERT_TRUE(r.ground.grounded) << pre << "\n" << r.all;
    EXPECT_EQ(ground_actions_named(*r.ground.grounded, "generator"), 1u) << pre;
    EXPECT_EQ(r.all.find("generator"), std::string::npos) << pre << "\n" << r.all;
  }
}

TEST(GroundEquality, FalseWithAParameterBesideItStillRulesTheActionOut) {
  std::string domain = lamps_domain("(power)");
  const std::string plain = ":precondition (power) :effect (on ?l)";
  domain.replace(domain.find(plain), plain.size(), ":precondition (and (power) (= l1 l2)) :effect (on ?l)");
  const Loaded r = load_and_ground(domain, kLampsProblem);
  ASSERT_TRUE(r.ground.grounded) << r.all;
  EXPECT_EQ(ground_actions_named(*r.ground.grounded, "switch-on"), 0u) << r.all;
  EXPECT_NE(r.all.find("action 'switch-on' can never apply: its precondition (= l1 l2) is false"), std::string::npos)
      << r.all;
}

const char* kYamlRooms =
    "domain: rooms\n"
    "types:\n"
    "  room: [ra, rb]\n"
    "predicates:\n"
    "  reported: []\n"
    "  seen: [room]\n"
    "actions:\n"
    "  look:\n"
    "    params: {x: room}\n"
    "    add: [seen(x)]\n"
    "  report:\n"
    "    pre: [PRE]\n"
    "    add: [reported]\n"
    "init: []\n"
    "goal: [reported]\n";

std::string yaml_rooms(const std::string& pre) {
  std::string text = kYamlRooms;
  return text.replace(text.find("PRE"), 3, pre);
}

TEST(GroundEquality, YamlFalseComparisonOfObjectsRulesTheActionOut) {
  for (const std::string pre : {"ra == rb", "ra != ra"}) {
    const Loaded r = load_and_ground_yaml(yaml_rooms(pre));
    ASSERT_TRUE(r.ground.grounded) << pre << "\n" << r.all;
    EXPECT_EQ(ground_actions_named(*r.ground.grounded, "report"), 0u) << pre;
    EXPECT_NE(
        r.all.find("t.yaml:12:11: warning: action 'report' can never apply: its precondition " + pre + " is false"),
        std::string::npos)
        << pre << "\n"
        << r.all;
  }
  for (const std::string pre : {"ra != rb", "rb == rb"}) {
    const Loaded r = load_and_ground_yaml(yaml_rooms(pre));
    ASSERT_TRUE(r.ground.grounded) << pre << "\n" << r.all;
    EXPECT_EQ(ground_actions_named(*r.ground.grounded, "report"), 1u) << pre << "\n" << r.all;
  }
}

// ----- M6: a ground (in)equality in a goal -----------------------------------------------------

const char* kTasksDomain =
    "(define (domain tasks) (:types task ghost)\n"
    "(:predicates (done ?t - task) (scared ?g - ghost))\n"
    "(:action finish :parameters (?t - task) :effect (done ?t)))\n";

std::string tasks_problem(const std::string& goal) {
  return "(define (problem p) (:domain tasks) (:objects t1 t2 - task)\n(:init)\n(:goal " + goal + "))\n";
}

TEST(GroundEqualityInGoal, TrueIsDroppedInAPlainConjunction) {
  for (const std::string goal : {"(and (done t1) (not (= t1 t2)))", "(and (= t2 t2) (done t1))"}) {
    const Loaded r = load_and_ground(kTasksDomain, tasks_problem(goal));
    ASSERT_TRUE(r.load.domain) << goal << "\n" << r.all;
    ASSERT_EQ(r.load.domain->goal.size(), 1u) << goal;
    EXPECT_EQ(r.load.domain->predicate(r.load.domain->goal[0].predicate).name, "done") << goal;
    // The domain's `scared` is for the vacuous-goal tests: its unused-predicate warning is expected.
    EXPECT_EQ(r.all, "d.pddl:2:32: warning: predicate 'scared' is never used by any action, init or goal\n") << goal;
  }
}

TEST(GroundEqualityInGoal, FalseMakesTheGoalUnsatisfiableAtItsPlace) {
  for (const std::string goal : {"(and (done t1) (= t1 t2))", "(not (= t1 t1))", "(or (= t1 t2) (not (= t2 t2)))"}) {
    const Loaded r = load_and_ground(kTasksDomain, tasks_problem(goal));
    ASSERT_TRUE(r.load.domain) << goal << "\n" << r.all;
    ASSERT_TRUE(r.ground.grounded) << goal;
    // No action reaches the goal.
    bool reachable = true;
    for (const Atom& atom : r.load.domain->goal) {
      const LiteralId l = r.ground.grounded->find_literal(atom);
      if (l < 0 || r.ground.grounded->achievers_of(l).empty()) reachable = false;
    }
    EXPECT_FALSE(reachable) << goal;
    EXPECT_NE(r.all.find("p.pddl:3:"), std::string::npos) << goal << "\n" << r.all;
    EXPECT_NE(r.all.find("warning: the goal can never hold: "), std::string::npos) << goal << "\n" << r.all;
    EXPECT_EQ(r.all.find("only meaningful"), std::string::npos) << goal << "\n" << r.all;
  }
  const Loaded r = load_and_ground(kTasksDomain, tasks_problem("(and (done t1) (= t1 t2))"));
  EXPECT_NE(r.all.find("p.pddl:3:24: warning: the goal can never hold: (= t1 t2) at 3:24 is false"), std::string::npos)
      << r.all;
}

TEST(GroundEqualityInGoal, EveryFalseDisjunctIsNamed) {
  const Loaded r =
      load_and_ground(kTasksDomain, tasks_problem("(or (exists (?g - ghost) (scared ?g)) (and (done t1) (= t1 t2)))"));
  ASSERT_TRUE(r.load.domain) << r.all;
  EXPECT_NE(r.all.find("the goal can never hold: every disjunct is false: the exists at 3:13 ranges over type "
                       "'ghost', which has no objects; (= t1 t2) at 3:62 is false"),
            std::string::npos)
      << r.all;
  EXPECT_EQ(r.all.find("reach-goal"), std::string::npos) << r.all;
}

// ----- H1: a goal that grounds to no literal ---------------------------------------------------

TEST(EmptyGoal, AGoalThatAsksForNothingHoldsInInit) {
  for (const std::string goal : {"(forall (?g - ghost) (scared ?g))", "(= t1 t1)", "(and (not (= t1 t2)) (= t2 t2))",
                                 "(not (exists (?g - ghost) (scared ?g)))"}) {
    const Loaded r = load_and_ground(kTasksDomain, tasks_problem(goal));
    ASSERT_TRUE(r.ground.grounded) << goal << "\n" << r.all;
    const Grounded& g = *r.ground.grounded;
    ASSERT_FALSE(g.goal.empty()) << goal;
    for (LiteralId l : g.goal) EXPECT_NE(std::find(g.init.begin(), g.init.end(), l), g.init.end()) << goal;
  }
}

TEST(EmptyGoal, AGoalWithLiteralsIsLeftAlone) {
  const Loaded r = load_and_ground(kTasksDomain, tasks_problem("(and (forall (?g - ghost) (scared ?g)) (done t2))"));
  ASSERT_TRUE(r.load.domain) << r.all;
  ASSERT_EQ(r.load.domain->goal.size(), 1u);
  EXPECT_EQ(r.load.domain->predicate(r.load.domain->goal[0].predicate).name, "done");
  EXPECT_TRUE(r.load.domain->init.empty());
}

// ----- M5: literals no action can change ----------------------------------------------------------

// `dock` needs every room clean; nothing makes a room dirty, only `mop` cleans one, and `key`
// is never taken away. 40 spare rooms were never dirty.
std::string cleaning_domain(int spare_rooms) {
  std::string rooms = "ra, rb";
  for (int i = 0; i < spare_rooms; ++i) rooms += ", x" + std::to_string(i);
  return "domain: clean\n"
         "types:\n"
         "  room: [" +
         rooms +
         "]\n"
         "predicates:\n"
         "  dirty: [room]\n"
         "  key: []\n"
         "  docked: []\n"
         "actions:\n"
         "  mop:\n"
         "    params: {x: room}\n"
         "    pre: [dirty(x), key]\n"
         "    del: [dirty(x)]\n"
         "  dock:\n"
         "    pre: [key, {forall: {q: room}, pre: [not dirty(q)]}]\n"
         "    add: [docked]\n"
         "init: [dirty(ra), key]\n"
         "goal: [docked]\n";
}

TEST(InvariantLiterals, NeverAddedNegationsAndNeverDeletedAtomsLeaveThePreconditions) {
  const Loaded r = load_and_ground_yaml(cleaning_domain(40));
  ASSERT_TRUE(r.ground.grounded) << r.all;
  const Grounded& g = *r.ground.grounded;
  std::vector<std::string> dock_pre, mop_pre;
  for (const GroundAction& a : g.actions) {
    const std::string& name = g.domain->action(a.template_index).name;
    for (LiteralId l : a.pre) (name == "dock" ? dock_pre : mop_pre).push_back(g.literal_name(l));
  }
  // !dirty(ra) can become true (mop deletes it); the spare rooms' and rb's always are, and key is
  // never deleted.
  EXPECT_EQ(dock_pre, std::vector<std::string>{"!dirty(ra)"});
  EXPECT_EQ(mop_pre, std::vector<std::string>{"dirty(ra)"});
}

TEST(InvariantLiterals, KeptInTheFullGroundingAndWhenInitDisagrees) {
  // Without reachability the preconditions stay as written.
  const LoadResult load = load_domain_text(cleaning_domain(2), "t.yaml");
  ASSERT_TRUE(load.domain);
  GroundLimits full;
  full.reachable_only = false;
  const GroundResult r = ground(*load.domain, full);
  ASSERT_TRUE(r.grounded);
  std::size_t dock_pre = 0;
  for (const GroundAction& a : r.grounded->actions)
    if (r.grounded->domain->action(a.template_index).name == "dock") dock_pre = a.pre.size();
  EXPECT_EQ(dock_pre, 5u);  // key and !dirty of the four rooms
}

// ----- L7: `when` items that do nothing ---------------------------------------------------------

std::string with_when(const std::string& item) {
  return "domain: w\n"
         "types:\n"
         "  room: [ra, rb]\n"
         "predicates:\n"
         "  dusty: [room]\n"
         "  adj: [room, room]\n"
         "actions:\n"
         "  sweep:\n"
         "    params: {x: room}\n"
         "    del: [dusty(x)]\n"
         "    when:\n"
         "      - " +
         item +
         "\n"
         "init: [dusty(ra), dusty(rb), adj(ra, rb)]\n"
         "goal: [not dusty(ra)]\n";
}

TEST(IdleWhen, AWhenItemWithoutEffectsIsWarnedAbout) {
  for (const std::string item : {"{forall: {y: room}, if: [adj(x, y), dusty(y)]}", "{if: [dusty(x)], add: []}"}) {
    const Loaded r = load_and_ground_yaml(with_when(item));
    ASSERT_TRUE(r.load.domain) << item << "\n" << r.all;
    EXPECT_NE(r.all.find("t.yaml:12:9: warning: a conditional effect of action 'sweep' has no add or del: it does "
                         "nothing"),
              std::string::npos)
        << item << "\n"
        << r.all;
  }
}

TEST(IdleWhen, AWhenItemThatAddsAndDeletesOneAtomIsWarnedAbout) {
  const Loaded r =
      load_and_ground_yaml(with_when("{forall: {y: room}, if: [adj(x, y)], add: [dusty(y)], del: [dusty(y)]}"));
  ASSERT_TRUE(r.load.domain) << r.all;
  EXPECT_NE(r.all.find("t.yaml:12:69: warning: a conditional effect of action 'sweep' adds and deletes dusty(y): the "
                       "add wins, so the delete does nothing (also at 12:52)"),
            std::string::npos)
      << r.all;
  // Different atoms: no warning.
  const Loaded ok =
      load_and_ground_yaml(with_when("{forall: {y: room}, if: [adj(x, y)], add: [dusty(y)], del: [dusty(x)]}"));
  EXPECT_EQ(ok.all.find("conditional effect"), std::string::npos) << ok.all;
}

// The same warnings for PDDL's (when ...), from the same function (model::idle_effect_warnings).
std::string with_pddl_when(const std::string& effect) {
  return "(define (domain w) (:requirements :adl)\n"
         "(:types room)\n"
         "(:predicates (dusty ?r - room) (adj ?a ?b - room))\n"
         "(:action sweep :parameters (?x - room)\n"
         " :effect (and (not (dusty ?x))\n"
         "  " +
         effect + ")))\n";
}
const char* kWhenProblem =
    "(define (problem p) (:domain w) (:objects ra rb - room)\n"
    "(:init (dusty ra) (dusty rb) (adj ra rb)) (:goal (not (dusty ra))))\n";

TEST(IdleWhen, APddlWhenWithoutEffectsIsWarnedAboutOnce) {
  for (const std::string effect :
       {"(when (dusty ?x) (and))", "(forall (?y - room) (when (adj ?x ?y) (and)))",
        "(when (dusty ?x) (forall (?y - room) (and)))", "(when (dusty ?x) (when (adj ?x ?x) (and)))"}) {
    const Loaded r = load_and_ground(with_pddl_when(effect), kWhenProblem);
    ASSERT_TRUE(r.load.domain) << effect << "\n" << r.all;
    const std::string warning = "warning: a conditional effect of action 'sweep' has no add or del: it does nothing";
    const std::size_t at = r.all.find(warning);
    EXPECT_NE(at, std::string::npos) << effect << "\n" << r.all;
    EXPECT_EQ(r.all.find(warning, at + 1), std::string::npos) << effect << "\n" << r.all;
  }
  const Loaded at = load_and_ground(with_pddl_when("(when (dusty ?x) (and))"), kWhenProblem);
  EXPECT_NE(at.all.find("d.pddl:6:4: warning: a conditional effect of action 'sweep' has no add or del"),
            std::string::npos)
      << at.all;
  // Effects under an inner forall or when, or beside them: no warning.
  for (const std::string effect : {"(when (dusty ?x) (forall (?y - room) (adj ?x ?y)))",
                                   "(and (when (dusty ?x) (adj ?x ?x)) (when (adj ?x ?x) (dusty ?x)))",
                                   "(when (dusty ?x) (and (adj ?x ?x) (when (adj ?x ?x) (dusty ?x))))"}) {
    const Loaded ok = load_and_ground(with_pddl_when(effect), kWhenProblem);
    ASSERT_TRUE(ok.load.domain) << effect << "\n" << ok.all;
    EXPECT_EQ(ok.all.find("conditional effect"), std::string::npos) << effect << "\n" << ok.all;
  }
}

TEST(IdleWhen, APddlWhenThatAddsAndDeletesOneAtomIsWarnedAbout) {
  const Loaded r = load_and_ground(
      with_pddl_when("(forall (?y - room) (when (adj ?x ?y) (and (dusty ?y) (not (dusty ?y)))))"), kWhenProblem);
  ASSERT_TRUE(r.load.domain) << r.all;
  EXPECT_NE(r.all.find("d.pddl:6:63: warning: a conditional effect of action 'sweep' adds and deletes dusty(y): the "
                       "add wins, so the delete does nothing (also at 6:47)"),
            std::string::npos)
      << r.all;
  const Loaded ok = load_and_ground(
      with_pddl_when("(forall (?y - room) (when (adj ?x ?y) (and (dusty ?y) (not (dusty ?x)))))"), kWhenProblem);
  EXPECT_EQ(ok.all.find("conditional effect"), std::string::npos) << ok.all;
}

// ----- M4: quantifiers where YAML has none --------------------------------------------------------

TEST(YamlQuantifiers, AQuantifiedGoalIsRefusedByName) {
  for (const std::string goal :
       {"[{forall: {q: room}, pre: [not dusty(q)]}]", "[dusty(ra), {exists: {q: room}, pre: [dusty(q)]}]",
        "{or: [[dusty(ra)], [{exists: {q: room}, pre: [dusty(q)]}]]}"}) {
    std::string text = with_when("{if: [dusty(x)], add: [adj(x, x)]}");
    const std::string plain = "goal: [not dusty(ra)]";
    text.replace(text.find(plain), plain.size(), "goal: " + goal);
    const Loaded r = load_and_ground_yaml(text);
    EXPECT_FALSE(r.load.domain) << goal;
    EXPECT_NE(r.all.find("error: quantified goals are not supported in YAML goals"), std::string::npos) << goal << "\n"
                                                                                                        << r.all;
  }
}

TEST(YamlQuantifiers, AQuantifierInAWhensIfIsRefusedByName) {
  const Loaded r = load_and_ground_yaml(with_when("{if: [{exists: {y: room}, pre: [adj(x, y)]}], add: [dusty(x)]}"));
  EXPECT_FALSE(r.load.domain);
  EXPECT_NE(r.all.find("t.yaml:12:16: error: 'exists' is not supported in the 'if' of a conditional effect"),
            std::string::npos)
      << r.all;
}

// ----- M2: the goal's compilation keeps its names to itself ---------------------------------------

TEST(CompiledGoal, AnUnreachableDisjunctiveGoalIsNotReportedByItsAuxiliaryAction) {
  const Loaded r = load_and_ground(lamps_domain("(= l1 l2)"),
                                   "(define (problem p) (:domain lamps) (:init) (:goal (or (on l1) (on l2))))\n");
  ASSERT_TRUE(r.ground.grounded) << r.all;
  EXPECT_EQ(r.all.find("reach-goal"), std::string::npos) << r.all;
  EXPECT_EQ(r.all.find("goal-reached"), std::string::npos) << r.all;
  const Domain& d = *r.load.domain;
  ASSERT_EQ(d.goal.size(), 1u);
  EXPECT_TRUE(is_compiled_goal_predicate(d, d.goal[0].predicate));
  EXPECT_FALSE(is_compiled_goal_predicate(d, 0));
}

}  // namespace
}  // namespace btforge::model
