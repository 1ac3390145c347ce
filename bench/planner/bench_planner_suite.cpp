// The planning benchmark over the STRIPS suite (tests/support/strips_suite.hpp): per domain,
// instances solved, grounding and planning time, plan length (the executed actions of the
// planned tree ticked from init), tree size and which method produced the tree; plan length
// against the optimum where A* on h_max finds it within its bound, and against the greedy
// search's plan in LAMA-first's configuration (FF and landmark count with preferred operators,
// lazy, after action elimination), the stand-in for LAMA-first that cannot run here.
//
//   bench_planner_suite [--per-domain K] [--domains a,b] [--astar-states N] [--astar-seconds S]
//                       [--csv FILE] [--write-dir DIR] [--cpu-limit]
//
// --cpu-limit: the search's 10 s bound counts CPU seconds of the thread instead of wall time.
//
// Times are CPU seconds of this (single-threaded) process; wall seconds are printed too.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "tests/support/strips_suite.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/search/search.hpp"
#include "btforge/planner/solve.hpp"
#include "bench/planner/bench_util.hpp"

using namespace btforge;
using bench::cpu_seconds;
using bench::median;

namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

struct Row {
  std::string domain, name;
  int size = 0;
  bool loaded = false;
  std::string status, method, reason;
  double ground_s = 0, plan_s = 0, plan_wall_s = 0;
  std::size_t literals = 0, actions = 0;
  std::size_t executed = 0, nodes = 0;
  bool pabt_solved = false;
  std::size_t pabt_executed = 0;
  long greedy = -1;   // greedy search plan after action elimination, -1 when none
  long optimal = -1;  // A* on h_max, -1 when not within its bound
  int hmax0 = -1;     // h_max of init: a lower bound
};

}  // namespace

int main(int argc, char** argv) {
  int per_domain = 10;
  std::set<std::string> only;
  planner::SearchLimits astar;
  astar.max_states = 300'000;
  astar.max_seconds = 3.0;
  std::string csv, write_dir;
  bool cpu_limit = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--per-domain" && more)
      per_domain = std::atoi(argv[++i]);
    else if (a == "--astar-states" && more)
      astar.max_states = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--astar-seconds" && more)
      astar.max_seconds = std::atof(argv[++i]);
    else if (a == "--csv" && more)
      csv = argv[++i];
    else if (a == "--cpu-limit")
      cpu_limit = true;
    else if (a == "--write-dir" && more)
      write_dir = argv[++i];
    else if (a == "--domains" && more) {
      std::string s = argv[++i];
      for (std::size_t p = 0; p != std::string::npos;) {
        const std::size_t q = s.find(',', p);
        only.insert(s.substr(p, q == std::string::npos ? q : q - p));
        p = q == std::string::npos ? q : q + 1;
      }
    } else {
      std::fprintf(stderr,
                   "usage: %s [--per-domain K] [--domains a,b] [--astar-states N] [--astar-seconds S] [--csv FILE] "
                   "[--write-dir DIR] [--cpu-limit]\n",
                   argv[0]);
      return 2;
    }
  }
  std::vector<Row> rows;
  for (const bench::Instance& inst : bench::suite(per_domain)) {
    if (!only.empty() && !only.count(inst.domain)) continue;
    if (!write_dir.empty()) std::ofstream(write_dir + "/" + inst.name + ".yaml") << inst.yaml;
    Row r;
    r.domain = inst.domain;
    r.name = inst.name;
    r.size = inst.size;
    double c0 = cpu_seconds();
    model::LoadResult lr = model::load_domain_text(inst.yaml, inst.name + ".yaml");
    if (!lr.domain) {
      for (const auto& d : lr.diagnostics) std::fprintf(stderr, "%s\n", d.str().c_str());
      r.status = "load-error";
      rows.push_back(r);
      continue;
    }
    auto domain = std::make_unique<model::Domain>(std::move(*lr.domain));
    model::GroundResult gr = model::ground(*domain);
    r.ground_s = cpu_seconds() - c0;
    if (!gr.grounded) {
      r.status = "ground-error";
      for (const auto& d : gr.diagnostics) r.reason += d.str() + "; ";
      rows.push_back(r);
      continue;
    }
    r.loaded = true;
    const model::Grounded& g = *gr.grounded;
    r.literals = g.literal_count();
    r.actions = g.action_count();
    const planner::Problem problem = planner::Problem::from_grounded(g);

    c0 = cpu_seconds();
    const double w0 = wall_seconds();
    planner::SolveOptions options;
    if (cpu_limit) {
      // The 10 s bound in CPU seconds of this thread: on a loaded machine wall time is not ours.
      options.limits.max_seconds = 1e6;
      options.search.max_seconds = 10.0;
      options.search.cpu_time = true;
    }
    const planner::Result res = planner::solve(problem, options);
    r.plan_s = cpu_seconds() - c0;
    r.plan_wall_s = wall_seconds() - w0;
    r.status = planner::to_string(res.status);
    r.method = res.method;
    r.reason = res.reason;
    r.executed = res.stats.executed_actions;
    r.nodes = res.stats.nodes;

    const planner::Result pabt = planner::plan(problem);
    r.pabt_solved = pabt.status == planner::Status::Solved;
    r.pabt_executed = pabt.stats.executed_actions;
    planner::SearchLimits gl;
    gl.max_seconds = 10.0;
    // LAMA-first's configuration: FF and landmark count, each with a preferred-operator queue.
    planner::GreedyOptions lama;
    lama.type_based = lama.novelty = false;
    const planner::SearchResult gs = planner::greedy_search(problem, gl, lama);
    if (gs.outcome == planner::SearchOutcome::Found)
      r.greedy = static_cast<long>(planner::eliminate_redundant_actions(g, problem.init, problem.goal, gs.plan).size());
    if (std::getenv("BENCH_WASTAR")) {
      for (int w : {1, 2, 3}) {
        const planner::SearchResult ws = planner::weighted_astar_search(problem, astar, w);
        std::fprintf(stderr, "  w%d: %s %zu states %llu %.3fs\n", w,
                     ws.outcome == planner::SearchOutcome::Found ? "found" : "no", ws.plan.size(),
                     (unsigned long long)ws.stored, ws.seconds);
      }
    }
    const planner::SearchResult as = planner::astar_search(problem, astar);
    r.hmax0 = as.initial_h;
    if (as.outcome == planner::SearchOutcome::Found) r.optimal = static_cast<long>(as.plan.size());
    std::fprintf(stderr,
                 "%-22s %-9s %-15s ground %.3fs plan %.3fs (wall %.3f) len %zu nodes %zu pabt %s/%zu greedy %ld opt "
                 "%ld h %d%s%s\n",
                 r.name.c_str(), r.status.c_str(), r.method.c_str(), r.ground_s, r.plan_s, r.plan_wall_s, r.executed,
                 r.nodes, r.pabt_solved ? "ok" : "no", r.pabt_executed, r.greedy, r.optimal, r.hmax0,
                 r.reason.empty() ? "" : " : ", r.reason.substr(0, 160).c_str());
    rows.push_back(r);
  }
  if (!csv.empty()) {
    std::ofstream out(csv);
    out << "domain,instance,size,literals,actions,status,method,ground_s,plan_s,plan_wall_s,executed,nodes,pabt_solved,"
           "pabt_executed,greedy,optimal,hmax_init\n";
    for (const Row& r : rows)
      out << r.domain << ',' << r.name << ',' << r.size << ',' << r.literals << ',' << r.actions << ',' << r.status
          << ',' << r.method << ',' << r.ground_s << ',' << r.plan_s << ',' << r.plan_wall_s << ',' << r.executed << ','
          << r.nodes << ',' << r.pabt_solved << ',' << r.pabt_executed << ',' << r.greedy << ',' << r.optimal << ','
          << r.hmax0 << '\n';
  }
  // Per-domain table (markdown).
  std::printf(
      "| domain | sizes | solved | PA-BT alone | by search | ground ms median / max | plan ms median / max | length "
      "median | / optimal median, max (n) | / greedy median, max | nodes median |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> order;
  for (const Row& r : rows)
    if (std::find(order.begin(), order.end(), r.domain) == order.end()) order.push_back(r.domain);
  for (const std::string& d : order) {
    int n = 0, solved = 0, pabt = 0, search = 0, minsize = 1 << 30, maxsize = 0;
    std::vector<double> ground, plan, len, opt_ratio, greedy_ratio, nodes;
    for (const Row& r : rows) {
      if (r.domain != d) continue;
      ++n;
      minsize = std::min(minsize, r.size);
      maxsize = std::max(maxsize, r.size);
      if (!r.loaded) continue;
      ground.push_back(r.ground_s * 1e3);
      pabt += r.pabt_solved;
      if (r.status != "solved") continue;
      ++solved;
      search += r.method != "pabt";
      plan.push_back(r.plan_s * 1e3);
      len.push_back(static_cast<double>(r.executed));
      nodes.push_back(static_cast<double>(r.nodes));
      if (r.optimal > 0) opt_ratio.push_back(static_cast<double>(r.executed) / static_cast<double>(r.optimal));
      if (r.greedy > 0) greedy_ratio.push_back(static_cast<double>(r.executed) / static_cast<double>(r.greedy));
    }
    std::printf(
        "| %s | %d-%d | %d/%d | %d | %d | %.1f / %.1f | %.1f / %.1f | %.0f | %.2f, %.2f (%zu) | %.2f, %.2f | %.0f |\n",
        d.c_str(), minsize, maxsize, solved, n, pabt, search, median(ground), max_of(ground), median(plan),
        max_of(plan), median(len), median(opt_ratio), max_of(opt_ratio), opt_ratio.size(), median(greedy_ratio),
        max_of(greedy_ratio), median(nodes));
  }
  return 0;
}
