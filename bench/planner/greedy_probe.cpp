// One greedy search on a PDDL task with options from the command line, for studying the
// complete search's stages (not built by default targets' tests).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/heuristics/landmarks.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/planner/search/search.hpp"

using namespace btforge;

namespace {

// "(make_sandwich s b c)" -> "make_sandwich(s,b,c)", the grounded action's name.
std::string ground_name(std::string line) {
  std::string out;
  for (char& c : line) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto open = line.find('('), close = line.rfind(')');
  if (open == std::string::npos || close == std::string::npos) return {};
  std::string body = line.substr(open + 1, close - open - 1), word;
  std::vector<std::string> words;
  for (char c : body + " ")
    if (c == ' ') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  if (words.empty()) return {};
  out = words[0] + "(";
  for (std::size_t i = 1; i < words.size(); ++i) out += (i > 1 ? "," : "") + words[i];
  return out + ")";
}

// Follows a plan file (Fast Downward's sas_plan) and prints, per state on it, btforge's FF and
// landmark count, the number of applicable, helpful and landmark-preferred actions, and whether
// the plan's next action is helpful or landmark-preferred: where the guidance leaves the plan.
int along(const model::Grounded& g, const planner::Problem& p, const std::vector<char>& usable, const char* file) {
  std::map<std::string, model::ActionId> by_name;
  for (std::size_t a = 0; a < g.action_count(); ++a) by_name[g.actions[a].name] = static_cast<model::ActionId>(a);
  std::vector<model::ActionId> plan;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == ';') continue;
    const auto it = by_name.find(ground_name(line));
    if (it == by_name.end()) {
      std::fprintf(stderr, "no action %s\n", line.c_str());
      return 1;
    }
    plan.push_back(it->second);
  }
  const std::size_t words = (g.literal_count() + 63) / 64;
  const auto pack = [&](const model::State& s) {
    std::vector<std::uint64_t> w(words, 0);
    for (std::size_t l = 0; l < g.literal_count(); ++l)
      if (s.test(l)) w[l >> 6] |= std::uint64_t{1} << (l & 63);
    return w;
  };
  planner::RelaxedHeuristic h(g, p.goal, usable);
  model::State s = p.init;
  std::vector<std::uint64_t> packed = pack(s);
  planner::LandmarkGraph lm(g, p.goal, packed.data(), usable);
  std::printf("landmarks %zu\n", lm.size());
  for (std::size_t i = 0; i < lm.size(); ++i) {
    std::printf("  lm %zu %s%s <-", i, g.literal_name(lm.fact(i)).c_str(), lm.is_goal(i) ? " (goal)" : "");
    for (std::int32_t q : lm.parents(i)) std::printf(" %d", q);
    std::printf("\n");
  }
  std::vector<std::uint64_t> acc(lm.words()), next(lm.words());
  lm.initial(packed.data(), acc.data());
  std::vector<model::ActionId> helpful, applicable, lm_pref;
  for (std::size_t i = 0; i <= plan.size(); ++i) {
    const int ff = h.ff(packed.data(), &helpful);
    applicable.clear();
    for (std::size_t a = 0; a < g.action_count(); ++a)
      if ((usable.empty() || usable[a]) && model::applicable(g, static_cast<model::ActionId>(a), s))
        applicable.push_back(static_cast<model::ActionId>(a));
    lm.preferred(acc.data(), packed.data(), applicable, lm_pref);
    const bool last = i == plan.size();
    const model::ActionId a = last ? -1 : plan[i];
    const auto in = [&](const std::vector<model::ActionId>& v) { return std::find(v.begin(), v.end(), a) != v.end(); };
    std::printf("%3zu ff %3d lm %3d applicable %5zu helpful %3zu lmpref %4zu next %s%s%s  helpful:", i, ff,
                lm.count(acc.data(), packed.data()), applicable.size(), helpful.size(), lm_pref.size(),
                last ? "-" : g.actions[bt::to_index(a)].name.c_str(), !last && in(helpful) ? " H" : "",
                !last && in(lm_pref) ? " L" : "");
    for (model::ActionId x : helpful) std::printf(" %s", g.actions[bt::to_index(x)].name.c_str());
    std::printf("\n");
    if (last) break;
    model::apply(g, a, s);
    const std::vector<std::uint64_t> after = pack(s);
    lm.progress(acc.data(), after.data(), next.data());
    acc.swap(next);
    packed = after;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  planner::GreedyOptions o;
  planner::SearchLimits l;
  l.cpu_time = true;
  l.max_seconds = 30;
  const char* along_file = nullptr;
  // A switch sets its option; a valued flag reads the next argument.
  const std::map<std::string, std::function<void()>> switches = {
      {"--nolm", [&] { o.landmarks = false; }},
      {"--nopref", [&] { o.preferred = false; }},
      {"--disj", [&] { o.disjunctive_landmarks = true; }},
      {"--nolmpref", [&] { o.landmark_preferred = false; }},
      {"--idorder", [&] { o.id_order = true; }},
      {"--notype", [&] { o.type_based = false; }},
      {"--nonovel", [&] { o.novelty = false; }},
  };
  const auto count = [](const char* v) { return std::strtoull(v, nullptr, 10); };
  const std::map<std::string, std::function<void(const char*)>> valued = {
      {"--boost", [&](const char* v) { o.boost = std::atoi(v); }},
      {"--work", [&](const char* v) { l.max_work = count(v); }},
      {"--states", [&](const char* v) { l.max_states = count(v); }},
      {"--seconds", [&](const char* v) { l.max_seconds = std::atof(v); }},
      {"--seed", [&](const char* v) { o.seed = count(v); }},
      {"--stall", [&](const char* v) { o.stall_work = count(v); }},
      {"--along", [&](const char* v) { along_file = v; }},
  };
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (const auto s = switches.find(a); s != switches.end()) {
      s->second();
    } else if (const auto v = valued.find(a); v != valued.end() && i + 1 < argc) {
      v->second(argv[++i]);
    } else {
      std::fprintf(stderr, "unknown %s%s\n", a.c_str(), v != valued.end() ? " (without its value)" : "");
      return 2;
    }
  }
  const model::LoadResult lr = model::load_pddl_files(argv[1], argv[2]);
  if (!lr.domain) return 1;
  model::GroundResult gr = model::ground(*lr.domain);
  if (!gr.grounded) return 1;
  const planner::Problem p = planner::Problem::from_grounded(*gr.grounded);
  const planner::Analysis an(p);
  std::vector<char> usable(gr.grounded->action_count(), 0);
  for (std::size_t i = 0; i < usable.size(); ++i) usable[i] = an.usable(static_cast<model::ActionId>(i)) ? 1 : 0;
  if (along_file) return along(*gr.grounded, p, usable, along_file);
  const double t0 = planner::thread_cpu_seconds();
  const planner::SearchResult r = planner::greedy_search(p, l, o, usable);
  std::printf("outcome=%d plan=%zu expanded=%llu evaluated=%llu stored=%llu work=%llu best_h=%d h0=%d cpu=%.2f %s\n",
              static_cast<int>(r.outcome), r.plan.size(), (unsigned long long)r.expanded,
              (unsigned long long)r.evaluated, (unsigned long long)r.stored, (unsigned long long)r.work, r.best_h,
              r.initial_h, planner::thread_cpu_seconds() - t0, r.reason.c_str());
}
