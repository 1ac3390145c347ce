// Properties over random domains (fixed seeds): valid random domains load and ground with
// consistent ids; random edits of valid text never crash or throw the loader.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "btforge/model/grounding.hpp"
#include "tests/model/test_util.hpp"

namespace btforge::model {
namespace {

// A random valid domain: a few base types and maybe a union, predicates of arity 0-3, actions
// whose literals use parameters of exactly the slot type or constants of it.
std::string random_domain(std::mt19937& rng) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int n_base = pick(1, 3);
  std::vector<std::vector<std::string>> objects(static_cast<std::size_t>(n_base));
  std::vector<std::string> type_names;
  std::string text = "domain: random\ntypes:\n";
  int obj_counter = 0;
  for (int t = 0; t < n_base; ++t) {
    type_names.push_back("t" + std::to_string(t));
    const int n = pick(1, 4);
    text += "  " + type_names.back() + ": [";
    for (int i = 0; i < n; ++i) {
      objects[bt::to_index(t)].push_back("o" + std::to_string(obj_counter++));
      text += (i ? ", " : "") + objects[bt::to_index(t)].back();
    }
    text += "]\n";
  }
  if (n_base > 1 && pick(0, 1)) {
    type_names.push_back("u");
    text += "  u: [t0, t1]\n";
    std::vector<std::string> u = objects[0];
    u.insert(u.end(), objects[1].begin(), objects[1].end());
    objects.push_back(u);
  }
  const int n_types = static_cast<int>(type_names.size());
  const int n_preds = pick(1, 4);
  std::vector<std::vector<int>> pred_types;
  text += "predicates:\n";
  for (int p = 0; p < n_preds; ++p) {
    const int arity = pick(0, 3);
    pred_types.emplace_back();
    text += "  q" + std::to_string(p) + ": [";
    for (int i = 0; i < arity; ++i) {
      pred_types.back().push_back(pick(0, n_types - 1));
      text += (i ? ", " : "") + type_names[bt::to_index(pred_types.back().back())];
    }
    text += "]\n";
  }
  auto random_literal = [&](const std::vector<std::pair<std::string, int>>& params) {
    const int p = pick(0, n_preds - 1);
    std::string lit = "q" + std::to_string(p);
    const auto& slots = pred_types[bt::to_index(p)];
    if (slots.empty()) return lit;
    lit += "(";
    for (std::size_t i = 0; i < slots.size(); ++i) {
      std::vector<std::string> choices;
      for (const auto& [name, type] : params)
        if (type == slots[i]) choices.push_back(name);
      if (choices.empty() || pick(0, 4) == 0) {
        const auto& objs = objects[bt::to_index(slots[i])];
        choices.push_back(objs[bt::to_index(pick(0, static_cast<int>(objs.size()) - 1))]);
      }
      lit += (i ? ", " : "") + choices[bt::to_index(pick(0, static_cast<int>(choices.size()) - 1))];
    }
    return lit + ")";
  };
  auto literal_list = [&](const std::vector<std::pair<std::string, int>>& params, int lo, int hi) {
    std::string out = "[";
    const int n = pick(lo, hi);
    for (int i = 0; i < n; ++i) out += (i ? ", " : "") + random_literal(params);
    return out + "]";
  };
  text += "actions:\n";
  const int n_actions = pick(1, 3);
  for (int a = 0; a < n_actions; ++a) {
    std::vector<std::pair<std::string, int>> params;
    const int n_params = pick(0, 3);
    text += "  act" + std::to_string(a) + ":\n    params: {";
    for (int i = 0; i < n_params; ++i) {
      params.emplace_back("v" + std::to_string(i), pick(0, n_types - 1));
      text += (i ? ", " : "") + params.back().first + ": " + type_names[bt::to_index(params.back().second)];
    }
    text += "}\n    pre: " + literal_list(params, 0, 3) + "\n    add: " + literal_list(params, 0, 3) +
            "\n    del: " + literal_list(params, 0, 2) + "\n";
    if (pick(0, 2) == 0) text += "    duration: " + std::to_string(pick(1, 5)) + "\n";
  }
  text += "init: " + literal_list({}, 0, 5) + "\ngoal: " + literal_list({}, 1, 3) + "\n";
  return text;
}

void check_consistent(const Domain& d, const Grounded& g) {
  ASSERT_NE(g.domain, nullptr);
  ASSERT_EQ(g.domain->name, d.name);
  // Literal count is the sum over predicates of the product of slot type sizes, twice for a
  // predicate used negated (its table of negated literals).
  std::set<PredicateId> negated;
  for (const auto& a : d.actions)
    for (const auto& lt : a.pre)
      if (lt.negated) negated.insert(lt.predicate);
  for (const auto& atom : d.goal)
    if (atom.negated) negated.insert(atom.predicate);
  std::size_t expected_literals = 0;
  for (std::size_t p = 0; p < d.predicates.size(); ++p) {
    std::size_t c = 1;
    for (TypeId t : d.predicates[p].params) c *= d.type(t).objects.size();
    expected_literals += negated.count(static_cast<PredicateId>(p)) ? 2 * c : c;
  }
  ASSERT_EQ(g.literal_count(), expected_literals);
  ASSERT_EQ(g.literal_names.size(), g.literal_count());
  ASSERT_EQ(g.vocabulary.conditions().size(), g.literal_count());
  ASSERT_EQ(g.vocabulary.actions().size(), g.action_count());
  std::set<std::string> names;
  for (std::size_t i = 0; i < g.literal_count(); ++i) {
    const Atom& atom = g.literals[i];
    const Predicate& p = d.predicate(atom.predicate);
    ASSERT_EQ(atom.args.size(), p.params.size());
    for (std::size_t k = 0; k < atom.args.size(); ++k) EXPECT_TRUE(d.is_of_type(atom.args[k], p.params[k]));
    EXPECT_EQ(g.literal_names[i], d.atom_name(atom));
    EXPECT_EQ(g.vocabulary.conditions()[i].name, g.literal_names[i]);
    EXPECT_EQ(g.find_literal(atom), static_cast<LiteralId>(i));
    EXPECT_TRUE(names.insert(g.literal_names[i]).second) << "literal interned twice";
  }
  // Actions: exactly the bindings of distinct, type-correct objects, each with consistent ids.
  std::size_t expected_actions = 0;
  for (const auto& a : d.actions) {
    std::function<void(std::size_t, std::vector<ObjectId>&)> count = [&](std::size_t k, std::vector<ObjectId>& used) {
      if (k == a.param_types.size()) {
        ++expected_actions;
        return;
      }
      for (ObjectId o : d.type(a.param_types[k]).objects) {
        if (std::find(used.begin(), used.end(), o) != used.end()) continue;
        used.push_back(o);
        count(k + 1, used);
        used.pop_back();
      }
    };
    std::vector<ObjectId> used;
    count(0, used);
  }
  ASSERT_EQ(g.action_count(), expected_actions);
  auto instantiate = [&](const LiteralTemplate& lt, const std::vector<ObjectId>& args) {
    Atom atom{lt.predicate, {}, {}};
    atom.negated = lt.negated;
    for (const Term& t : lt.args) atom.args.push_back(t.is_param ? args[bt::to_index(t.index)] : t.index);
    return g.find_literal(atom);
  };
  for (std::size_t i = 0; i < g.action_count(); ++i) {
    const GroundAction& ga = g.actions[i];
    const ActionTemplate& a = d.action(ga.template_index);
    ASSERT_EQ(ga.args.size(), a.param_types.size());
    for (std::size_t k = 0; k < ga.args.size(); ++k) {
      EXPECT_TRUE(d.is_of_type(ga.args[k], a.param_types[k]));
      for (std::size_t j = 0; j < k; ++j) EXPECT_NE(ga.args[j], ga.args[k]);
    }
    EXPECT_EQ(ga.duration_ticks, a.duration_ticks);
    EXPECT_EQ(g.vocabulary.actions()[i].name, ga.name);
    EXPECT_TRUE(names.insert(ga.name).second) << "name used twice: " << ga.name;
    for (const auto* pair : {&a.pre, &a.add, &a.del}) {
      const auto& ids = pair == &a.pre ? ga.pre : pair == &a.add ? ga.add : ga.del;
      for (const auto& lt : *pair) {
        const LiteralId l = instantiate(lt, ga.args);
        ASSERT_GE(l, 0);
        EXPECT_NE(std::find(ids.begin(), ids.end(), l), ids.end());
      }
      for (LiteralId l : ids) ASSERT_LT(static_cast<std::size_t>(l), g.literal_count());
    }
  }
  for (std::size_t l = 0; l < g.literal_count(); ++l) {
    for (std::size_t a = 0; a < g.action_count(); ++a) {
      const auto& add = g.actions[a].add;
      const auto& del = g.actions[a].del;
      const bool adds = std::find(add.begin(), add.end(), static_cast<LiteralId>(l)) != add.end();
      const bool dels = std::find(del.begin(), del.end(), static_cast<LiteralId>(l)) != del.end();
      const auto& ach = g.achievers[l];
      const auto& dlt = g.deleters[l];
      EXPECT_EQ(adds, std::find(ach.begin(), ach.end(), static_cast<ActionId>(a)) != ach.end());
      EXPECT_EQ(dels, std::find(dlt.begin(), dlt.end(), static_cast<ActionId>(a)) != dlt.end());
    }
  }
  ASSERT_EQ(g.goal.size(), d.goal.size());
  for (std::size_t i = 0; i < d.goal.size(); ++i) EXPECT_EQ(g.goal[i], g.find_literal(d.goal[i]));
  if (!negated.empty()) return;  // init also holds the negations of what it does not list
  ASSERT_EQ(g.init.size(), d.init.size());
}

TEST(Property, RandomValidDomainsGroundConsistently) {
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const std::string text = random_domain(rng);
    const LoadResult r = load_domain_text(text, "random.yaml");
    ASSERT_TRUE(r.domain.has_value()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().str()) << "\n" << text;
    for (const auto& d : r.diagnostics) ASSERT_EQ(d.severity, Severity::Warning) << d.str();
    GroundLimits full;
    full.reachable_only = false;  // check_consistent counts every binding
    const GroundResult gr = ground(*r.domain, full);
    ASSERT_TRUE(gr.grounded.has_value());
    for (const auto& d : gr.diagnostics) ASSERT_EQ(d.severity, Severity::Warning) << d.str();
    check_consistent(*r.domain, *gr.grounded);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// Random byte edits of valid domains: the loader returns (never throws), every diagnostic is
// located within the text, and a domain that still loads still grounds.
TEST(Property, RandomEditsNeverCrashTheLoader) {
  const std::string alphabet = "()[]{},:-'\"#&*!|>? \n\tabxyz019";
  int failed_loads = 0;
  for (std::uint32_t seed = 1; seed <= 1500; ++seed) {
    std::mt19937 rng(seed);
    std::string text = seed % 3 == 0 ? testing::base_text() : random_domain(rng);
    const int edits = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const auto pos = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
      const char c = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
      switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
        case 0: text.erase(pos, 1); break;
        case 1: text.insert(pos, 1, c); break;
        default: text[pos] = c; break;
      }
    }
    LoadResult r;
    ASSERT_NO_THROW(r = load_domain_text(text, "edit.yaml")) << text;
    const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
    for (const auto& d : r.diagnostics) {
      EXPECT_LE(d.loc.line, lines) << d.str();
      EXPECT_FALSE(d.message.empty());
    }
    EXPECT_EQ(r.domain.has_value(), !has_errors(r.diagnostics));
    if (!r.domain) {
      ++failed_loads;
      continue;
    }
    GroundLimits limits;
    limits.max_ground_actions = 100000;
    limits.reachable_only = false;
    const GroundResult gr = ground(*r.domain, limits);
    if (gr.grounded) check_consistent(*r.domain, *gr.grounded);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(failed_loads, 300);  // the edits do break most files
}

}  // namespace
}  // namespace btforge::model
