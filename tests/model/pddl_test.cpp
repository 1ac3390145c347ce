// The PDDL reader: types, constants, negative preconditions, equality and PDDL's parameter
// semantics, down to grounding; and its YAML conversion grounds to the same task.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/yaml_writer.hpp"

namespace btforge::model {
namespace {

const std::string kDomains = std::string(BTFORGE_SOURCE_DIR) + "/domains/pddl/";

Domain load_pair(const std::string& domain, const std::string& problem) {
  LoadResult r = load_pddl_text(domain, "d.pddl", problem, "p.pddl");
  std::string all;
  for (const auto& d : r.diagnostics) all += d.str() + "\n";
  EXPECT_TRUE(r.domain.has_value()) << all;
  return r.domain ? std::move(*r.domain) : Domain{};
}

Grounded ground_ok(const Domain& d, bool reachable_only = true) {
  GroundLimits limits;
  limits.reachable_only = reachable_only;
  GroundResult r = ground(d, limits);
  EXPECT_TRUE(r.grounded.has_value()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().str());
  return r.grounded ? std::move(*r.grounded) : Grounded{};
}

bool has_action(const Grounded& g, const std::string& name) {
  return std::any_of(g.actions.begin(), g.actions.end(), [&](const GroundAction& a) { return a.name == name; });
}
LiteralId literal(const Grounded& g, const std::string& name) {
  auto it = std::find(g.literal_names.begin(), g.literal_names.end(), name);
  return it == g.literal_names.end() ? -1 : static_cast<LiteralId>(it - g.literal_names.begin());
}
const GroundAction* action(const Grounded& g, const std::string& name) {
  for (const auto& a : g.actions)
    if (a.name == name) return &a;
  return nullptr;
}

TEST(Pddl, DoorDomainReadsTypesConstantsNegationAndEquality) {
  const LoadResult r = load_pddl_files(kDomains + "door-domain.pddl", kDomains + "door-problem.pddl");
  ASSERT_TRUE(r.domain.has_value()) << r.diagnostics.front().str();
  const Domain& d = *r.domain;
  EXPECT_EQ(d.name, "door");
  EXPECT_EQ(d.problem_name, "fetch-cup");
  // The constant comes first, then the problem's objects.
  ASSERT_EQ(d.objects.size(), 5u);
  EXPECT_EQ(d.objects[0].name, "hall");
  // item covers its subtype key: cup and brass-key.
  const auto item = d.find_type("item");
  ASSERT_TRUE(item);
  EXPECT_EQ(d.type(*item).objects.size(), 2u);
  const auto open = d.find_action("open-door");
  ASSERT_TRUE(open);
  const ActionTemplate& a = d.action(*open);
  EXPECT_FALSE(a.distinct_params);
  ASSERT_EQ(a.pre.size(), 4u);
  EXPECT_TRUE(a.pre[2].negated);
  const ActionTemplate& move = d.action(*d.find_action("move"));
  ASSERT_EQ(move.constraints.size(), 1u);
  EXPECT_FALSE(move.constraints[0].equal);
  ASSERT_EQ(d.goal.size(), 2u);
  EXPECT_TRUE(d.goal[1].negated);
}

TEST(Pddl, NegatedLiteralsAreAddedByTheActionsThatDeleteTheAtom) {
  const LoadResult r = load_pddl_files(kDomains + "door-domain.pddl", kDomains + "door-problem.pddl");
  ASSERT_TRUE(r.domain.has_value());
  const Grounded g = ground_ok(*r.domain);
  const LiteralId locked = literal(g, "locked(kitchen-door)");
  const LiteralId unlocked = literal(g, "!locked(kitchen-door)");
  ASSERT_GE(locked, 0);
  ASSERT_GE(unlocked, 0);
  EXPECT_EQ(g.complement_of(locked), unlocked);
  EXPECT_EQ(g.find_literal(g.literal(unlocked)), unlocked);
  // Locked in init: its negation is not.
  EXPECT_NE(std::find(g.init.begin(), g.init.end(), locked), g.init.end());
  EXPECT_EQ(std::find(g.init.begin(), g.init.end(), unlocked), g.init.end());
  // Never opened in init: "!open" holds.
  EXPECT_NE(std::find(g.init.begin(), g.init.end(), literal(g, "!open(kitchen-door)")), g.init.end());
  const GroundAction* unlock = action(g, "unlock(kitchen-door,brass-key,hall,kitchen)");
  ASSERT_NE(unlock, nullptr);
  EXPECT_NE(std::find(unlock->add.begin(), unlock->add.end(), unlocked), unlock->add.end());
  EXPECT_NE(std::find(unlock->del.begin(), unlock->del.end(), locked), unlock->del.end());
  const auto& achievers = g.achievers_of(unlocked);
  EXPECT_EQ(achievers.size(), 2u);  // unlock from either side of the door
  const GroundAction* open = action(g, "open-door(kitchen-door,hall,kitchen)");
  ASSERT_NE(open, nullptr);
  EXPECT_NE(std::find(open->pre.begin(), open->pre.end(), unlocked), open->pre.end());
  // The negated leaf's spelling is a condition of the vocabulary.
  EXPECT_TRUE(g.vocabulary.find("!locked(kitchen-door)").has_value());
  // Static connects(...) is compiled away, the equality constraint prunes move(hall,hall,...).
  EXPECT_EQ(open->pre.size(), 3u);
  EXPECT_FALSE(has_action(g, "move(hall,hall,kitchen-door)"));
  EXPECT_TRUE(has_action(g, "move(hall,kitchen,kitchen-door)"));
}

TEST(Pddl, ParametersMayCoincideUnlessTheDomainSaysOtherwise) {
  const std::string domain = R"((define (domain rovers-ish)
    (:requirements :strips :typing :equality)
    (:types rover waypoint)
    (:predicates (at ?r - rover ?w - waypoint) (visible ?a ?b - waypoint) (sent ?w - waypoint))
    (:action communicate
      :parameters (?r - rover ?x ?y - waypoint)
      :precondition (and (at ?r ?x) (visible ?x ?y))
      :effect (sent ?y))
    (:action beam
      :parameters (?r - rover ?x ?y - waypoint)
      :precondition (and (at ?r ?x) (visible ?x ?y) (not (= ?x ?y)))
      :effect (sent ?y))))";
  const std::string problem = R"((define (problem p) (:domain rovers-ish)
    (:objects r1 - rover w1 w2 - waypoint)
    (:init (at r1 w1) (visible w1 w1) (visible w1 w2))
    (:goal (and (sent w1)))))";
  const Grounded g = ground_ok(load_pair(domain, problem));
  EXPECT_TRUE(has_action(g, "communicate(r1,w1,w1)"));
  EXPECT_TRUE(has_action(g, "communicate(r1,w1,w2)"));
  EXPECT_FALSE(has_action(g, "beam(r1,w1,w1)"));
  EXPECT_TRUE(has_action(g, "beam(r1,w1,w2)"));
}

TEST(Pddl, CaseInsensitiveNamesEitherTypesAndComments) {
  const std::string domain = R"(; comment
    (DEFINE (DOMAIN Mixed) ; trailing comment
    (:REQUIREMENTS :STRIPS :TYPING)
    (:types cat dog - animal bowl)
    (:predicates (fed ?a - (either cat dog)) (full ?b - bowl))
    (:action feed :parameters (?a - (either cat dog) ?b - bowl)
      :precondition (Full ?b) :effect (and (fed ?a) (not (full ?b))))))";
  const std::string problem = R"((define (problem p) (:domain mixed)
    (:objects Tom - cat rex - dog b1 - bowl)
    (:init (full b1))
    (:goal (and (fed tom)))))";
  const Domain d = load_pair(domain, problem);
  EXPECT_EQ(d.name, "mixed");
  const Grounded g = ground_ok(d);
  EXPECT_TRUE(has_action(g, "feed(tom,b1)"));
  EXPECT_TRUE(has_action(g, "feed(rex,b1)"));
}

TEST(Pddl, ProblemFileFirstIsNamed) {
  const LoadResult r = load_pddl_files(kDomains + "door-problem.pddl", kDomains + "door-domain.pddl");
  ASSERT_FALSE(r.domain.has_value());
  EXPECT_NE(r.diagnostics.front().message.find("btforge takes the domain file first"), std::string::npos)
      << r.diagnostics.front().str();
}

TEST(Pddl, IsPddlFileByExtensionOrFirstCharacter) {
  EXPECT_TRUE(is_pddl_file(kDomains + "door-domain.pddl"));
  EXPECT_FALSE(is_pddl_file(std::string(BTFORGE_SOURCE_DIR) + "/domains/door.yaml"));
}

// The converted YAML grounds to the same literals and actions, in the same order.
void expect_same_grounding(const Grounded& a, const Grounded& b) {
  EXPECT_EQ(a.literal_names, b.literal_names);
  ASSERT_EQ(a.actions.size(), b.actions.size());
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    EXPECT_EQ(a.actions[i].name, b.actions[i].name);
    EXPECT_EQ(a.actions[i].pre, b.actions[i].pre) << a.actions[i].name;
    EXPECT_EQ(a.actions[i].add, b.actions[i].add) << a.actions[i].name;
    EXPECT_EQ(a.actions[i].del, b.actions[i].del) << a.actions[i].name;
  }
  EXPECT_EQ(a.init, b.init);
  EXPECT_EQ(a.goal, b.goal);
}

TEST(Pddl, ConvertedYamlGroundsToTheSameTask) {
  for (const std::string name : {"door", "blocksworld", "logistics"}) {
    SCOPED_TRACE(name);
    const LoadResult p = load_pddl_files(kDomains + name + "-domain.pddl", kDomains + name + "-problem.pddl");
    ASSERT_TRUE(p.domain.has_value()) << p.diagnostics.front().str();
    const std::string yaml = to_yaml(*p.domain, "converted");
    const LoadResult y = load_domain_text(yaml, "converted.yaml");
    ASSERT_TRUE(y.domain.has_value()) << y.diagnostics.front().str() << "\n" << yaml;
    for (const auto& d : y.diagnostics) EXPECT_NE(d.severity, Severity::Error) << d.str();
    for (bool reachable : {true, false})
      expect_same_grounding(ground_ok(*p.domain, reachable), ground_ok(*y.domain, reachable));
  }
}

// One bad name is one error: the '-' after it has a name before it, a refused one.
TEST(Pddl, ARefusedObjectNameIsOneError) {
  const std::string domain = "(define (domain d) (:predicates (p)) (:action a :parameters () :effect (p)))";
  for (const std::string objects : {"b\xc3\xa9"
                                    "b - object",
                                    "x b\xc3\xa9"
                                    "b - object",
                                    "(q) - object"}) {
    SCOPED_TRACE(objects);
    const LoadResult r = load_pddl_text(
        domain, "d.pddl", "(define (problem q) (:domain d) (:objects " + objects + ") (:init) (:goal (p)))", "q.pddl");
    ASSERT_FALSE(r.domain.has_value());
    int errors = 0;
    for (const auto& d : r.diagnostics) errors += d.severity == Severity::Error;
    EXPECT_EQ(errors, 1) << r.diagnostics.back().str();
  }
  // A '-' with nothing at all before it is still an error of its own.
  const LoadResult r = load_pddl_text(
      domain, "d.pddl", "(define (problem q) (:domain d) (:objects - object) (:init) (:goal (p)))", "q.pddl");
  ASSERT_FALSE(r.domain.has_value());
  EXPECT_NE(r.diagnostics.front().message.find("with no name before it"), std::string::npos);
}

// PDDL's implicit `object` of a task without objects names nothing: the converted YAML leaves it
// out rather than earn a "type 'object' has no objects" warning.
TEST(Pddl, ConvertedTaskWithoutObjectsHasNoEmptyObjectType) {
  const LoadResult p =
      load_pddl_text(R"((define (domain cc) (:requirements :strips)
    (:predicates (a) (b)) (:action go :parameters () :precondition (a) :effect (b))))",
                     "cc-domain.pddl", "(define (problem p) (:domain cc) (:init (a)) (:goal (b)))", "cc-p.pddl");
  ASSERT_TRUE(p.domain.has_value()) << p.diagnostics.front().str();
  const std::string yaml = to_yaml(*p.domain, "converted");
  EXPECT_EQ(yaml.find("object"), std::string::npos) << yaml;
  const LoadResult y = load_domain_text(yaml, "converted.yaml");
  ASSERT_TRUE(y.domain.has_value()) << yaml;
  for (const auto& d : y.diagnostics) ADD_FAILURE() << d.str();
  expect_same_grounding(ground_ok(*p.domain), ground_ok(*y.domain));
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

// IPC storage declares `area - object` and then `area - surface`; Fast Downward's translator
// gives the type both parents, so an area is a surface.
TEST(Pddl, ATypeDeclaredTwiceGetsBothParents) {
  const std::string domain = R"((define (domain storage-like) (:requirements :strips :typing)
    (:types hoist surface place area - object
            container depot - place
            storearea transitarea - area
            area crate - surface)
    (:predicates (clear ?s - storearea) (on ?c - crate ?s - surface) (in ?x - (either storearea crate) ?p - place)
                 (done ?h - hoist))
    (:action drop :parameters (?h - hoist ?c - crate ?a - storearea ?p - place)
      :precondition (and (clear ?a) (in ?a ?p)) :effect (and (on ?c ?a) (not (clear ?a)) (done ?h)))))";
  const std::string problem = R"((define (problem p) (:domain storage-like)
    (:objects h - hoist c - crate sa - storearea d - depot)
    (:init (clear sa) (in sa d))
    (:goal (on c sa))))";
  const Domain d = load_pair(domain, problem);
  auto members = [&](const std::string& type) {
    std::vector<std::string> out;
    for (ObjectId o : d.type(*d.find_type(type)).objects) out.push_back(d.object(o).name);
    return out;
  };
  EXPECT_EQ(members("surface"), (std::vector<std::string>{"c", "sa"}));
  EXPECT_EQ(members("area"), (std::vector<std::string>{"sa"}));
  EXPECT_EQ(members("place"), (std::vector<std::string>{"d"}));
  EXPECT_EQ(members("object").size(), 4u);
  const Grounded g = ground_ok(d);
  EXPECT_TRUE(has_action(g, "drop(h,c,sa,d)"));
  EXPECT_GE(literal(g, "on(c,sa)"), 0);
  const LoadResult y = load_domain_text(to_yaml(d, "converted"), "converted.yaml");
  ASSERT_TRUE(y.domain.has_value()) << y.diagnostics.front().str() << "\n" << to_yaml(d, "converted");
  expect_same_grounding(g, ground_ok(*y.domain));
}

TEST(Pddl, ATypeWithTwoParentsInAChainAndEitherTypes) {
  // b has parents a and c; d is below b; an (either a x) parameter takes objects of d.
  const std::string domain = R"((define (domain dag) (:requirements :strips :typing)
    (:types a c x - object b - a b - c d - b)
    (:predicates (pa ?v - a) (pc ?v - c) (px ?v - (either c x)) (done))
    (:action go :parameters (?v - d) :precondition (and (pa ?v) (pc ?v) (px ?v)) :effect (done))))";
  const std::string problem = R"((define (problem p) (:domain dag) (:objects o - d y - x)
    (:init (pa o) (pc o) (px o) (px y)) (:goal (done))))";
  const Domain d = load_pair(domain, problem);
  const Grounded g = ground_ok(d);
  EXPECT_TRUE(has_action(g, "go(o)"));
  // A type that is not above another is refused as an argument.
  const LoadResult bad = load_pddl_text(domain, "d.pddl", R"((define (problem p) (:domain dag)
    (:objects y - x) (:init (pa y)) (:goal (done))))",
                                        "p.pddl");
  ASSERT_FALSE(bad.domain);
  EXPECT_NE(bad.diagnostics.front().message.find("type mismatch: 'y' is a 'x'"), std::string::npos)
      << bad.diagnostics.front().str();
}

// Fast Downward does not check a predicate's argument types: `(at ?v - (either car bike))` read
// with a parameter `?v - vehicle`, the parent of both, takes in every vehicle, so `go` grounds for
// the plain vehicle too. A type under none of the either's members is still refused, where it is.
TEST(Pddl, AnEitherArgumentUsedWithAParentOfItsMembersTakesThatParentIn) {
  const std::string domain = R"((define (domain misc) (:requirements :strips :typing)
    (:types vehicle place - object car bike - vehicle)
    (:predicates (at ?v - (either car bike) ?p - place) (road ?a ?b - place))
    (:action go :parameters (?v - vehicle ?a ?b - place)
      :precondition (and (at ?v ?a) (road ?a ?b)) :effect (and (not (at ?v ?a)) (at ?v ?b)))))";
  const std::string problem = R"((define (problem m) (:domain misc)
    (:objects c1 - car v1 - vehicle shop home - place)
    (:init (at c1 shop) (at v1 shop) (road shop home)) (:goal (and (at c1 home) (at v1 home)))))";
  const Domain d = load_pair(domain, problem);
  const Grounded g = ground_ok(d);
  EXPECT_TRUE(has_action(g, "go(c1,shop,home)"));
  EXPECT_TRUE(has_action(g, "go(v1,shop,home)"));
  EXPECT_GE(literal(g, "at(v1,home)"), 0);
}

// `(:types a - b)` with b never declared: Fast Downward's translator takes b as a type below
// object (set_supertypes in its pddl_parser), and so does btforge; an `a` is a `b`.
TEST(Pddl, AnUndeclaredParentTypeIsATypeBelowObject) {
  const std::string domain = R"((define (domain u) (:requirements :strips :typing) (:types a - b)
    (:predicates (q ?x - b) (r ?x - object))
    (:action go :parameters (?x - a) :precondition (and (q ?x) (r ?x)) :effect (not (q ?x)))))";
  const std::string problem = R"((define (problem up) (:domain u) (:objects x - a)
    (:init (q x) (r x)) (:goal (not (q x)))))";
  const Domain d = load_pair(domain, problem);
  const Grounded g = ground_ok(d);
  EXPECT_TRUE(has_action(g, "go(x)"));
}

// IPC tidybot's problem declares an object `cart` of type `cart`, which Fast Downward accepts.
TEST(Pddl, AnObjectMayBeNamedLikeItsType) {
  const std::string domain = R"((define (domain carts) (:requirements :strips :typing)
    (:types cart robot)
    (:predicates (holding ?r - robot ?c - cart) (free ?r - robot))
    (:action grasp :parameters (?r - robot ?c - cart)
      :precondition (free ?r) :effect (and (holding ?r ?c) (not (free ?r))))))";
  const std::string problem = R"((define (problem p) (:domain carts)
    (:objects cart - cart robot - robot)
    (:init (free robot))
    (:goal (holding robot cart))))";
  const Domain d = load_pair(domain, problem);
  const Grounded g = ground_ok(d);
  EXPECT_TRUE(has_action(g, "grasp(robot,cart)"));
}

// As Fast Downward reads them: floortile's action `up` beside its predicate `up`, rubiks-cube's
// action `f` (a genome control word). Their leaves are numbered from NAME.1, so a tree names the
// condition and the action apart and the genome reads `f.1(a)` as a leaf; plans print `(f a)`.
TEST(Pddl, AnActionMayBeNamedLikeAPredicateOrAGenomeControlWord) {
  const std::string domain = R"((define (domain tiles) (:requirements :strips)
    (:predicates (up ?a ?b) (at ?a) (turned ?a))
    (:action up :parameters (?a ?b) :precondition (and (at ?a) (up ?a ?b)) :effect (and (at ?b) (not (at ?a))))
    (:action f :parameters (?a) :precondition (at ?a) :effect (turned ?a))))";
  const std::string problem = R"((define (problem p) (:domain tiles) (:objects x y)
    (:init (at x) (up x y)) (:goal (and (at y) (turned y)))))";
  const Domain d = load_pair(domain, problem);
  const Grounded g = ground_ok(d);
  EXPECT_GE(literal(g, "up(x,y)"), 0);
  EXPECT_TRUE(has_action(g, "up.1(x,y)"));
  EXPECT_TRUE(has_action(g, "f.1(y)"));
  EXPECT_FALSE(has_action(g, "f(y)"));
}

// Small PDDL tasks name predicates `p`, `s` or `p2`: they are read, and their conditions are
// NAME.0(...), so a genome does not take them for control nodes and no action leaf shares the name.
TEST(Pddl, APredicateMayBeNamedLikeAGenomeControlWord) {
  const std::string domain = R"((define (domain d) (:requirements :strips)
    (:predicates (p ?a) (s) (p2 ?a ?b))
    (:action p :parameters (?a) :precondition (s) :effect (and (p ?a) (not (s))))))";
  const std::string problem = R"((define (problem x) (:domain d) (:objects a b)
    (:init (s) (p2 a b)) (:goal (p a))))";
  const Domain d = load_pair(domain, problem);
  ASSERT_EQ(d.predicates.size(), 3U);
  EXPECT_EQ(d.predicates[0].name, "p");
  const Grounded g = ground_ok(d);
  EXPECT_GE(literal(g, "p.0(a)"), 0);
  EXPECT_GE(literal(g, "s.0"), 0);
  EXPECT_GE(literal(g, "p2.0(a,b)"), 0);
  EXPECT_TRUE(has_action(g, "p.1(a)"));
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

const char* kCostDomain = R"((define (domain roads) (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (visited ?p - place))
  (:functions (total-cost) - number (road-length ?a ?b - place) - number)
  (:action drive :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (road-length ?a ?b))))
  (:action visit :parameters (?p - place)
    :precondition (at ?p) :effect (and (visited ?p) (increase (total-cost) 2)))
  (:action wave :parameters (?p - place) :precondition (at ?p) :effect (visited ?p))))";

std::string cost_problem(bool metric) {
  return std::string(R"((define (problem r) (:domain roads) (:objects a b c - place)
    (:init (at a) (road a b) (road b c) (road a c) (= (total-cost) 0) (= (road-length a b) 3) (= (road-length b c) 4))
    (:goal (visited c)))") +
         (metric ? "(:metric minimize (total-cost))" : "") + ")";
}

int cost_of(const Grounded& g, const std::string& name) {
  const GroundAction* a = action(g, name);
  return a ? a->cost : -1;
}

// :action-costs: a constant increase, a static function of the parameters from :init, an action
// without an increase (cost 0), and a road whose length :init does not give (never applicable).
TEST(PddlCosts, ConstantAndFunctionCostsUnderTheMetric) {
  const Domain d = load_pair(kCostDomain, cost_problem(true));
  EXPECT_TRUE(d.action_costs);
  ASSERT_EQ(d.functions.size(), 1u);
  EXPECT_EQ(d.function_values.size(), 2u);
  const Grounded g = ground_ok(d);
  EXPECT_EQ(cost_of(g, "drive(a,b)"), 3);
  EXPECT_EQ(cost_of(g, "drive(b,c)"), 4);
  EXPECT_EQ(cost_of(g, "visit(c)"), 2);
  EXPECT_EQ(cost_of(g, "wave(c)"), 0);
  EXPECT_FALSE(has_action(g, "drive(a,c)"));  // (road-length a c) is undefined
}

// Without a metric every action costs 1, as Fast Downward reads it.
TEST(PddlCosts, WithoutAMetricEveryActionCostsOne) {
  const Domain d = load_pair(kCostDomain, cost_problem(false));
  EXPECT_FALSE(d.action_costs);
  const Grounded g = ground_ok(d);
  EXPECT_EQ(cost_of(g, "drive(a,b)"), 1);
  EXPECT_EQ(cost_of(g, "wave(c)"), 1);
  EXPECT_TRUE(has_action(g, "drive(a,c)"));
}

std::string first_error(const std::string& domain, const std::string& problem) {
  const LoadResult r = load_pddl_text(domain, "d.pddl", problem, "p.pddl");
  EXPECT_FALSE(r.domain);
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error) return d.message;
  return "";
}

TEST(PddlCosts, NumericFluentsBeyondTotalCostStayRefusedByName) {
  std::string dom = kCostDomain;
  // A function in a precondition, a fluent other than total-cost increased, another metric.
  std::string d1 = dom;
  d1.replace(d1.find(":precondition (at ?p) :effect (and (visited ?p)"), 21,
             ":precondition (and (at ?p) (> (road-length ?p ?p) 1))");
  EXPECT_NE(first_error(d1, cost_problem(true)).find("numeric fluents (:numeric-fluents) are not supported"),
            std::string::npos);
  std::string d2 = dom;
  d2.replace(d2.find("(increase (total-cost) 2)"), 25, "(increase (road-length ?p ?p) 2)");
  EXPECT_NE(first_error(d2, cost_problem(true)).find("numeric fluents (:numeric-fluents) are not supported"),
            std::string::npos);
  std::string p = cost_problem(false);
  p.insert(p.size() - 1, "(:metric maximize (total-cost))");
  EXPECT_NE(first_error(dom, p).find("plan metrics other than (minimize (total-cost))"), std::string::npos);
  std::string d3 = dom;
  d3.replace(d3.find("(increase (total-cost) 2)"), 25, "(increase (total-cost) -2)");
  EXPECT_NE(first_error(d3, cost_problem(true)).find("an action cost is a non-negative integer"), std::string::npos);
}

// A misspelt total-cost is an unknown function, and a condition connective in an effect is out
// of place; neither is a request for an unsupported feature.
TEST(PddlCosts, WrongConstructsInEffectsAreNamedForWhatTheyAre) {
  std::string typo = kCostDomain;
  typo.replace(typo.find("(increase (total-cost) 2)"), 25, "(increase (totalcost) 2)");
  const std::string typo_error = first_error(typo, cost_problem(true));
  EXPECT_NE(typo_error.find("unknown function 'totalcost'"), std::string::npos) << typo_error;
  EXPECT_NE(typo_error.find("did you mean 'total-cost'?"), std::string::npos) << typo_error;
  EXPECT_EQ(typo_error.find("numeric fluents"), std::string::npos) << typo_error;

  for (const char* connective : {"imply", "or"}) {
    std::string d = kCostDomain;
    d.replace(d.find(":effect (visited ?p))"), 20,
              std::string(":effect (and (visited ?p) (") + connective + " (at ?p) (not (at ?p))))");
    const std::string e = first_error(d, cost_problem(true));
    EXPECT_NE(e.find(std::string("'") + connective + "' is a condition, not an effect"), std::string::npos) << e;
    EXPECT_NE(e.find("(when CONDITION EFFECT)"), std::string::npos) << e;
  }
}

TEST(YamlCosts, CostPerActionMakesPlansMinimiseCost) {
  const std::string yaml = R"(domain: c
types:
  place: [a, b]
predicates:
  at: [place]
actions:
  walk:
    params: {x: place, y: place}
    pre: [at(x)]
    add: [at(y)]
    del: [at(x)]
    cost: 5
  jump:
    params: {x: place, y: place}
    pre: [at(x)]
    add: [at(y)]
    del: [at(x)]
init: [at(a)]
goal: [at(b)]
)";
  const LoadResult r = load_domain_text(yaml, "c.yaml");
  ASSERT_TRUE(r.domain) << (r.diagnostics.empty() ? "" : r.diagnostics.front().str());
  EXPECT_TRUE(r.domain->action_costs);
  const Grounded g = ground_ok(*r.domain);
  EXPECT_EQ(cost_of(g, "walk(a,b)"), 5);
  EXPECT_EQ(cost_of(g, "jump(a,b)"), 1);
  std::string bad = yaml;
  bad.replace(bad.find("cost: 5"), 7, "cost: -5");
  const LoadResult b = load_domain_text(bad, "c.yaml");
  ASSERT_FALSE(b.domain);
  EXPECT_NE(b.diagnostics.front().message.find("cost of action 'walk' must be a whole number from 0 to 1000000000"),
            std::string::npos)
      << b.diagnostics.front().str();
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

// What YAML cannot say is refused by name at its declaration, never written as another task: an
// action cost from a function (YAML's cost: is a constant) and an object named like a type.
TEST(Pddl, ConvertRefusesFunctionCostsAndObjectsNamedLikeTypes) {
  const LoadResult costed = load_pddl_text(
      "(define (domain roads) (:requirements :typing :action-costs) (:types city)\n"
      " (:predicates (at ?c - city)) (:functions (total-cost) - number (dist ?a ?b - city) - number)\n"
      " (:action drive :parameters (?a ?b - city) :precondition (at ?a)\n"
      "  :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (dist ?a ?b)))))\n",
      "d.pddl",
      "(define (problem p) (:domain roads) (:objects x y - city)\n"
      " (:init (at x) (= (dist x y) 3) (= (dist y x) 3) (= (dist x x) 0) (= (dist y y) 0) (= (total-cost) 0))\n"
      " (:goal (at y)) (:metric minimize (total-cost)))\n",
      "p.pddl");
  ASSERT_TRUE(costed.domain.has_value()) << costed.diagnostics.front().str();
  const std::string cost_why = yaml_unwritable(*costed.domain);
  EXPECT_EQ(cost_why.rfind("d.pddl:4:39:", 0), 0u) << cost_why;  // at its increase
  EXPECT_NE(cost_why.find("action 'drive' costs dist"), std::string::npos) << cost_why;

  const LoadResult named = load_pddl_text(
      "(define (domain depots) (:requirements :typing) (:types depot - place)\n"
      " (:predicates (at ?p - place)) (:action go :parameters (?a ?b - place) :precondition (at ?a)\n"
      "  :effect (and (not (at ?a)) (at ?b))))\n",
      "d.pddl",
      "(define (problem p) (:domain depots) (:objects depot - depot home - place)\n (:init (at home)) (:goal (at "
      "depot)))\n",
      "p.pddl");
  ASSERT_TRUE(named.domain.has_value()) << named.diagnostics.front().str();
  const std::string name_why = yaml_unwritable(*named.domain);
  EXPECT_EQ(name_why.rfind("p.pddl:1:", 0), 0u) << name_why;
  EXPECT_NE(name_why.find("object 'depot' has the name of a type"), std::string::npos) << name_why;
}

// YAML refuses a predicate or action named `p` (genome syntax); PDDL reads them, so convert
// names the one YAML cannot take.
TEST(Pddl, ConvertRefusesNamesYamlReserves) {
  const LoadResult r = load_pddl_text(
      "(define (domain d) (:requirements :strips)\n (:predicates (q) (p ?x))\n"
      " (:action a :parameters (?x) :precondition (q) :effect (p ?x)))\n",
      "d.pddl", "(define (problem x) (:domain d) (:objects o) (:init (q)) (:goal (p o)))\n", "p.pddl");
  ASSERT_TRUE(r.domain.has_value()) << r.diagnostics.front().str();
  const std::string why = yaml_unwritable(*r.domain);
  EXPECT_EQ(why.rfind("d.pddl:2:20:", 0), 0u) << why;
  EXPECT_NE(why.find("predicate 'p' is named like a genome control word"), std::string::npos) << why;
}

// A goal with a literal and its negation is an error at the later one whatever else the goal
// holds: a quantifier beside them, a derived literal, or a static atom (which init decides).
TEST(Pddl, ContradictoryGoalLiteralsAreAnErrorBesideAQuantifier) {
  const std::string domain = R"((define (domain c)
  (:requirements :adl :typing :derived-predicates)
  (:types thing)
  (:predicates (p ?x - thing) (fixed ?x - thing) (seen ?x - thing))
  (:derived (seen ?x - thing) (p ?x))
  (:action set :parameters (?x - thing) :precondition (fixed ?x) :effect (p ?x))))";
  const std::string head = "(define (problem c1) (:domain c) (:objects a b - thing) (:init (fixed a))\n";
  const struct {
    std::string goal;
    int column;
  } cases[] = {
      {"(:goal (and (forall (?x - thing) (fixed ?x)) (p a) (not (p a)))))", 58},
      {"(:goal (and (forall (?x - thing) (fixed ?x)) (not (seen a)) (seen a))))", 62},
      {"(:goal (and (fixed b) (exists (?x - thing) (p ?x)) (not (fixed b)))))", 58},
      {"(:goal (and (fixed a) (not (fixed a)) (forall (?x - thing) (p ?x)))))", 29},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.goal);
    const LoadResult r = load_pddl_text(domain, "d.pddl", head + c.goal, "p.pddl");
    EXPECT_FALSE(r.domain.has_value());
    ASSERT_FALSE(r.diagnostics.empty());
    const Diagnostic& e = r.diagnostics.front();
    EXPECT_EQ(e.severity, Severity::Error) << e.str();
    EXPECT_EQ(e.loc.file, "p.pddl");
    EXPECT_EQ(e.loc.line, 2) << e.str();
    EXPECT_EQ(e.loc.column, c.column) << e.str();
    EXPECT_NE(e.message.find("no state satisfies both"), std::string::npos) << e.str();
  }
}

}  // namespace
}  // namespace btforge::model
