// convert's YAML (btforge/model/yaml_writer.hpp) of ADL tasks: conditional effects, forall
// effects, quantified conditions and (in)equalities read back to the task PDDL gives, and what
// YAML cannot say (a disjunction) is refused at the PDDL connective that says it.
#include <gtest/gtest.h>

#include <cctype>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/yaml_writer.hpp"

namespace btforge::model {
namespace {

std::string diagnostics_text(const LoadResult& r) {
  std::string all;
  for (const auto& d : r.diagnostics) all += d.str() + "\n";
  return all;
}

Grounded ground_ok(const Domain& d, bool reachable_only, std::size_t variants) {
  GroundLimits limits;
  limits.reachable_only = reachable_only;
  limits.max_effect_variants = variants;
  GroundResult r = ground(d, limits);
  EXPECT_TRUE(r.grounded.has_value()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().str());
  return r.grounded ? std::move(*r.grounded) : Grounded{};
}

// The same literals, actions (preconditions, effects, conditional effects kept native, costs),
// init and goal, in the same order: what every planner and world reads of a task.
void expect_same_task(const Grounded& a, const Grounded& b) {
  EXPECT_EQ(a.literal_names, b.literal_names);
  ASSERT_EQ(a.actions.size(), b.actions.size());
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    const GroundAction& x = a.actions[i];
    const GroundAction& y = b.actions[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.args, y.args) << x.name;
    EXPECT_EQ(x.pre, y.pre) << x.name;
    EXPECT_EQ(x.add, y.add) << x.name;
    EXPECT_EQ(x.del, y.del) << x.name;
    EXPECT_EQ(x.cost, y.cost) << x.name;
    ASSERT_EQ(x.conditional.size(), y.conditional.size()) << x.name;
    for (std::size_t e = 0; e < x.conditional.size(); ++e) {
      EXPECT_EQ(x.conditional[e].condition, y.conditional[e].condition) << x.name << " effect " << e;
      EXPECT_EQ(x.conditional[e].add, y.conditional[e].add) << x.name << " effect " << e;
      EXPECT_EQ(x.conditional[e].del, y.conditional[e].del) << x.name << " effect " << e;
    }
  }
  ASSERT_EQ(a.axioms.size(), b.axioms.size());
  for (std::size_t i = 0; i < a.axioms.size(); ++i) {
    EXPECT_EQ(a.axioms[i].head, b.axioms[i].head) << "rule " << i;
    EXPECT_EQ(a.axioms[i].body, b.axioms[i].body) << "rule " << i;
  }
  EXPECT_EQ(a.init, b.init);
  EXPECT_EQ(a.goal, b.goal);
}

// Converts, reads back and compares under every grounding (reachable or not, conditional
// effects split into variants or kept).
void expect_round_trip(const Domain& pddl) {
  const std::string yaml = to_yaml(pddl, "converted");
  const LoadResult y = load_domain_text(yaml, "converted.yaml");
  ASSERT_TRUE(y.domain.has_value()) << diagnostics_text(y) << yaml;
  for (const auto& d : y.diagnostics) EXPECT_NE(d.severity, Severity::Error) << d.str() << "\n" << yaml;
  for (bool reachable : {true, false})
    for (std::size_t variants : {std::size_t{256}, std::size_t{1}}) {
      SCOPED_TRACE(std::string(reachable ? "reachable" : "all") + ", variants " + std::to_string(variants));
      expect_same_task(ground_ok(pddl, reachable, variants), ground_ok(*y.domain, reachable, variants));
    }
}

// The word at FILE:LINE:COL (the message's start) of `text`, the file named `file`.
std::string word_at(const std::string& message, const std::string& file, const std::string& text) {
  if (message.rfind(file + ":", 0) != 0) return "";
  std::istringstream in(message.substr(file.size() + 1));
  int line = 0, column = 0;
  char colon = 0;
  if (!(in >> line >> colon >> column) || colon != ':') return "";
  std::istringstream lines(text);
  std::string l;
  for (int i = 0; i < line && std::getline(lines, l);) ++i;
  if (column < 1 || static_cast<std::size_t>(column) > l.size()) return "";
  std::string word;
  for (std::size_t i = static_cast<std::size_t>(column) - 1; i < l.size() && (std::isalnum(l[i]) || l[i] == '-'); ++i)
    word += l[i];
  return word;
}

TEST(YamlWriter, ConditionalForallEffectsReadBack) {
  const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/tests/data/convert/";
  const LoadResult p = load_pddl_files(dir + "brief-domain.pddl", dir + "brief-problem.pddl");
  ASSERT_TRUE(p.domain.has_value()) << diagnostics_text(p);
  EXPECT_EQ(yaml_unwritable(*p.domain), "");
  const std::string yaml = to_yaml(*p.domain);
  EXPECT_NE(yaml.find("when:"), std::string::npos) << yaml;
  expect_round_trip(*p.domain);
}

// exists (hidden parameters, also one PDDL lets shadow a parameter's name), forall, imply over
// static atoms (decided by init: no disjunction left), when with an exists in its condition.
TEST(YamlWriter, QuantifiedConditionsReadBack) {
  const std::string domain = R"((define (domain keys)
 (:requirements :adl)
 (:types door key)
 (:constants k1 - key)
 (:predicates (locked ?d - door) (fits ?k - key ?d - door) (have ?k - key) (open ?d - door) (alarm) (quiet))
 (:action unlock :parameters (?d - door)
   :precondition (and (locked ?d) (exists (?k - key) (and (have ?k) (fits ?k ?d))))
   :effect (and (not (locked ?d)) (open ?d)))
 (:action shadow :parameters (?k - key)
   :precondition (and (have ?k) (exists (?k - key) (not (have ?k))))
   :effect (alarm))
 (:action hush :parameters ()
   :precondition (and (forall (?d - door) (imply (fits k1 ?d) (open ?d))) (not (forall (?k - key) (have ?k))))
   :effect (and (quiet) (when (exists (?d - door) (locked ?d)) (not (alarm)))
                (forall (?k - key) (when (and (have ?k) (not (alarm))) (not (have ?k)))))))
)";
  const std::string problem = R"((define (problem keys-p) (:domain keys)
 (:objects d1 d2 - door k2 k3 - key)
 (:init (locked d1) (locked d2) (fits k1 d1) (fits k2 d2) (have k1) (have k2))
 (:goal (and (open d1) (open d2) (quiet))))
)";
  const LoadResult p = load_pddl_text(domain, "d.pddl", problem, "p.pddl");
  ASSERT_TRUE(p.domain.has_value()) << diagnostics_text(p);
  EXPECT_EQ(yaml_unwritable(*p.domain), "");
  const std::string yaml = to_yaml(*p.domain);
  EXPECT_NE(yaml.find("exists:"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("k_2: key"), std::string::npos) << yaml;  // the shadowing ?k renamed
  expect_round_trip(*p.domain);
}

// A goal of ground alternatives is YAML's goal: {or: [...]}; one with an exists (a variable) is
// refused at the goal.
TEST(YamlWriter, GoalAlternativesReadBackAndAnExistsGoalIsRefused) {
  const std::string domain = R"((define (domain g) (:requirements :adl)
 (:types thing)
 (:predicates (pa ?x - thing) (qa ?x - thing))
 (:action set :parameters (?x - thing) :precondition (not (pa ?x)) :effect (pa ?x))
 (:action mark :parameters (?x - thing) :precondition (pa ?x) :effect (qa ?x)))
)";
  const std::string head = "(define (problem g1) (:domain g) (:objects a b - thing) (:init)\n";
  const LoadResult alternatives =
      load_pddl_text(domain, "d.pddl", head + " (:goal (or (and (qa a) (not (pa b))) (qa b))))\n", "p.pddl");
  ASSERT_TRUE(alternatives.domain.has_value()) << diagnostics_text(alternatives);
  EXPECT_EQ(yaml_unwritable(*alternatives.domain), "");
  EXPECT_NE(to_yaml(*alternatives.domain).find("goal:\n  or:\n    - - qa(a)\n      - not pa(b)\n    - - qa(b)\n"),
            std::string::npos)
      << to_yaml(*alternatives.domain);
  expect_round_trip(*alternatives.domain);

  const LoadResult exists =
      load_pddl_text(domain, "d.pddl", head + " (:goal (exists (?x - thing) (qa ?x))))\n", "p.pddl");
  ASSERT_TRUE(exists.domain.has_value()) << diagnostics_text(exists);
  const std::string why = yaml_unwritable(*exists.domain);
  EXPECT_EQ(why.rfind("p.pddl:2:10:", 0), 0u) << why;
  EXPECT_NE(why.find("an 'exists' in it"), std::string::npos) << why;
}

// A disjunction is refused at its connective: `or`, `imply`, a negated `and`.
TEST(YamlWriter, DisjunctionsAreRefusedAtTheirConnective) {
  const struct {
    std::string pre, word;
  } cases[] = {
      {"(or (p ?x) (q ?x))", "or"},
      {"(and (p ?x) (imply (q ?x) (r ?x)))", "imply"},
      {"(not (and (p ?x) (q ?x)))", "not"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.pre);
    const std::string domain =
        "(define (domain d) (:requirements :adl)\n (:predicates (p ?x) (q ?x) (r ?x) (done))\n"
        " (:action go :parameters (?x)\n  :precondition " +
        c.pre + "\n  :effect (done)))\n";
    const LoadResult p = load_pddl_text(
        domain, "d.pddl", "(define (problem x) (:domain d) (:objects a) (:init (q a)) (:goal (done)))", "p.pddl");
    ASSERT_TRUE(p.domain.has_value()) << diagnostics_text(p);
    const std::string why = yaml_unwritable(*p.domain);
    EXPECT_EQ(why.rfind("d.pddl:4:", 0), 0u) << why;
    EXPECT_EQ(word_at(why, "d.pddl", domain), c.word) << why;
    EXPECT_NE(why.find("disjunctive precondition"), std::string::npos) << why;
    EXPECT_NE(why.find("action 'go'"), std::string::npos) << why;
  }
}

// Random ADL tasks (fixed seeds): the conditions use and, not, =, forall and exists in either
// polarity, the effects forall and when; half of the tasks may also hold a disjunction in a
// precondition. Every task is converted and read back to the same ground task, or (only when
// it has a disjunction) refused at a connective of the file.
class AdlGen {
 public:
  explicit AdlGen(unsigned seed) : rng_(seed) {}
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  struct Var {
    std::string name, type;
  };
  std::string term(const std::vector<Var>& vars, const std::string& type) {
    std::vector<std::string> c = {type == "obj" ? "a" : "h"};
    for (const Var& v : vars)
      if (v.type == type) c.push_back(v.name);
    return c[bt::to_index(pick(static_cast<int>(c.size())))];
  }
  std::string atom(const std::vector<Var>& vars) {
    switch (pick(4)) {
      case 0: return "(pp " + term(vars, "obj") + ")";
      case 1: return "(rr " + term(vars, "obj") + " " + term(vars, "obj") + ")";
      case 2: return "(at " + term(vars, "obj") + " " + term(vars, "loc") + ")";
      default: return pick(2) ? "(ss)" : "(here " + term(vars, "loc") + ")";
    }
  }
  // A condition that, read with `positive` polarity, is a disjunction only when `disjunctive`.
  std::string cond(int depth, std::vector<Var> vars, bool positive, bool disjunctive) {
    const int k = depth <= 0 ? pick(3) : pick(9);
    const std::string type = pick(3) ? "obj" : "loc";
    switch (k) {
      case 0: return atom(vars);
      case 1: return "(not " + atom(vars) + ")";
      case 2:
        return pick(2) ? "(= " + term(vars, type) + " " + term(vars, type) + ")"
                       : "(not (= " + term(vars, type) + " " + term(vars, type) + "))";
      case 3:
      case 4: {
        // A conjunction where it stands: `and` when positive, `or` when negated.
        const bool as_or = disjunctive && pick(2) ? positive : !positive;
        disjunctions_ += as_or == positive;
        return std::string(as_or ? "(or " : "(and ") + cond(depth - 1, vars, positive, disjunctive) + " " +
               cond(depth - 1, vars, positive, disjunctive) + ")";
      }
      case 5:
        if (disjunctive && positive) {
          ++disjunctions_;
          return "(imply " + cond(depth - 1, vars, !positive, disjunctive) + " " +
                 cond(depth - 1, vars, positive, disjunctive) + ")";
        }
        return "(not " + cond(depth - 1, vars, !positive, disjunctive) + ")";
      case 6:
      case 7: {
        const Var v{"?q" + std::to_string(next_++), type};
        const std::string q = k == 6 ? "exists" : "forall";
        vars.push_back(v);
        return "(" + q + " (" + v.name + " - " + v.type + ") " + cond(depth - 1, vars, positive, disjunctive) + ")";
      }
      default: return atom(vars);
    }
  }
  std::string effect(const std::vector<Var>& vars) {
    std::string out;
    for (int i = 0, n = 1 + pick(2); i < n; ++i) out += " " + (pick(2) ? atom(vars) : "(not " + atom(vars) + ")");
    return out;
  }
  std::string effects(const std::vector<Var>& params) {
    // Only a precondition's disjunction is one YAML cannot say: a when's is not counted.
    const int before = disjunctions_;
    std::string out = "(and" + effect(params);
    for (int i = 0, n = pick(3); i < n; ++i) {
      std::vector<Var> vars = params;
      std::string open, close;
      if (pick(2)) {
        const Var v{"?e" + std::to_string(next_++), pick(2) ? "obj" : "loc"};
        vars.push_back(v);
        open = "(forall (" + v.name + " - " + v.type + ") ";
        close = ")";
      }
      // A when's condition may say anything: its disjuncts become effects of their own.
      out += " " + open +
             (pick(4) ? "(when " + cond(1, vars, true, true) + " (and" + effect(vars) + "))"
                      : "(and" + effect(vars) + ")") +
             close;
    }
    disjunctions_ = before;
    return out + ")";
  }
  std::string domain(bool disjunctive) {
    disjunctions_ = 0;
    const std::vector<Var> p1 = {{"?x", "obj"}, {"?l", "loc"}}, p2 = {{"?x", "obj"}, {"?y", "obj"}};
    return "(define (domain rnd) (:requirements :adl)\n"
           " (:types obj loc)\n (:constants a - obj h - loc)\n"
           " (:predicates (pp ?x - obj) (rr ?x ?y - obj) (at ?x - obj ?l - loc) (here ?l - loc) (ss))\n"
           " (:action act :parameters (?x - obj ?l - loc)\n  :precondition " +
           cond(2, p1, true, disjunctive) + "\n  :effect " + effects(p1) +
           ")\n"
           " (:action act2 :parameters (?x ?y - obj)\n  :precondition " +
           cond(2, p2, true, disjunctive) + "\n  :effect " + effects(p2) +
           ")\n"
           " (:action act3 :parameters ()\n  :precondition " +
           cond(1, {}, true, disjunctive) + "\n  :effect " + effects({}) + "))\n";
  }
  std::string problem() {
    const std::vector<std::string> objs = {"a", "b", "c"}, locs = {"h", "m"};
    std::vector<std::string> atoms = {"(ss)"};
    for (const auto& x : objs) {
      atoms.push_back("(pp " + x + ")");
      for (const auto& y : objs) atoms.push_back("(rr " + x + " " + y + ")");
      for (const auto& l : locs) atoms.push_back("(at " + x + " " + l + ")");
    }
    for (const auto& l : locs) atoms.push_back("(here " + l + ")");
    std::string init;
    for (const std::string& atom : atoms)
      if (pick(3) == 0) init += " " + atom;
    const auto conjunction = [&] {
      std::string goal = "(and";
      for (int i = 0, n = 1 + pick(3); i < n; ++i) {
        const std::string& atom = atoms[bt::to_index(pick(static_cast<int>(atoms.size())))];
        goal += " " + (pick(3) ? atom : "(not " + atom + ")");
      }
      return goal + ")";
    };
    // A quarter of the goals are alternatives of ground literals (YAML's goal: {or: [...]}).
    const std::string goal = pick(4) ? conjunction() : "(or " + conjunction() + " " + conjunction() + ")";
    return "(define (problem rp) (:domain rnd) (:objects b c - obj m - loc)\n (:init" + init + ")\n (:goal " + goal +
           "))\n";
  }
  int disjunctions() const { return disjunctions_; }

 private:
  std::mt19937 rng_;
  int next_ = 0;
  int disjunctions_ = 0;
};

TEST(YamlWriter, RandomAdlTasksReadBackOrAreRefusedAtADisjunction) {
  int converted = 0, refused = 0;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    AdlGen gen(seed);
    const bool disjunctive = seed % 2 == 0;
    const std::string domain = gen.domain(disjunctive);
    const int disjunctions = gen.disjunctions();
    const std::string problem = gen.problem();
    SCOPED_TRACE(domain + problem);
    const LoadResult p = load_pddl_text(domain, "d.pddl", problem, "p.pddl");
    // A goal with a literal and its negation is an error of the reader's: no task to convert.
    if (!p.domain) continue;
    const std::string why = yaml_unwritable(*p.domain);
    if (disjunctions == 0) {
      EXPECT_EQ(why, "");
    }
    if (!why.empty()) {
      ++refused;
      EXPECT_GT(disjunctions, 0) << why;
      EXPECT_NE(why.find("disjunctive precondition"), std::string::npos) << why;
      const std::string word = word_at(why, "d.pddl", domain);
      EXPECT_TRUE(word == "or" || word == "imply" || word == "not") << why << ": '" << word << "'";
      continue;
    }
    ++converted;
    expect_round_trip(*p.domain);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(converted, 150);
  EXPECT_GT(refused, 20);
}

}  // namespace
}  // namespace btforge::model
