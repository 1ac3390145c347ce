#pragma once
// The files of a GA run in --out DIR: generations.csv, best.genome, best.xml, planner.genome,
// planner.xml (when seeded), summary.json.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btforge/bt/vocabulary.hpp"
#include "btforge/ga/evolve.hpp"
#include "btforge/ga/state.hpp"

namespace btforge::ga {

// Header "generation,best,median,mean,evaluations,cache_hits,episodes,wall_seconds", one row per
// generation; counters and wall seconds are cumulative since the start of the run; costs are
// written with the shortest text that reads back to the same double.
std::string generations_csv(const std::vector<GenerationStats>& history);

// {status, best_fitness (= best_cost, its older name: the GA's figure, the cost plus the GA's
//  terms), best_genome, best_nodes, best_episodes, best_success_rate (tree returned Success),
//  best_goal_rate (every goal literal held at the end), best_cost_stddev, planner_fitness
//  (= planner_cost; when seeded), planner_genome, planner_nodes, held_out_episodes, held_out_seed,
//  held_out_best and held_out_planner ({cost as `btforge run` prints it, goal_rate, success_rate,
//  episodes}), beats_planner, held_out_winner ("best" or "planner": the tree that won the
//  held-out episodes, in best.genome or planner.genome; null without both figures),
//  planner_absent_reason (why the planner's figures are null; null when they are not),
//  held_out_seconds, generations, evaluations, cache_hits, episodes, wall_seconds (the held-out
//  episodes included), deterministic, config} and the keys of EvolveResult::task (the CLI's:
//  domain, problem, domain_file, problem_file, world, disturbances, policy). The CLI's `--json`
//  prints this.
nlohmann::json summary_json(const EvolveResult& result);
// Why `result` has no planner's tree (--from random without --keep-baseline, or no plan); empty
// when it has one.
std::string planner_absent_reason(const EvolveResult& result);

// Each writes atomically; empty string on success, else the reason.
std::string write_generations_csv(const std::string& path, const std::vector<GenerationStats>& history);
std::string write_best_genome(const std::string& path, const EvolveResult& result);
std::string write_best_xml(const std::string& path, const EvolveResult& result, const bt::Vocabulary& vocabulary);
std::string write_summary_json(const std::string& path, const EvolveResult& result);
// All of them into `dir` (created if needed); the planner's tree when the run has one (else a
// stale planner.* goes).
std::string write_outputs(const std::string& dir, const EvolveResult& result, const bt::Vocabulary& vocabulary);

}  // namespace btforge::ga
