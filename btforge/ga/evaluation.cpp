#include "btforge/ga/evaluation.hpp"

#include <atomic>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include <tbb/enumerable_thread_specific.h>

#include "btforge/sim/seed.hpp"
#include "btforge/sim/symbolic_world.hpp"

namespace btforge::ga {

// ---- LocalEvaluator

double at_goal_without_success(const sim::EpisodeResult& r, bool goal_reached, const model::CostWeights& w) {
  if (!goal_reached || r.outcome == sim::Outcome::Success) return 0.0;
  // What the domain's cost section charged for the outcome already counts towards it.
  const double charged = r.outcome == sim::Outcome::Timeout ? w.timeout : w.failure;
  return std::max(0.0, w.per_unmet_goal - charged);
}

struct LocalEvaluator::Impl {
  sim::EpisodePool pool;
  EpisodeSettings settings;
  DistanceFactory make_distance;
  std::mutex distance_mutex;
  tbb::enumerable_thread_specific<std::unique_ptr<GoalDistance>> distances;
  Impl(WorldFactory f, EpisodeSettings s, int t, DistanceFactory d)
      : pool(std::move(f), t), settings(s), make_distance(std::move(d)) {}

  // The calling thread's measure; null when there is none or its weight is 0.
  GoalDistance* distance() {
    if (!make_distance || settings.distance_weight == 0.0) return nullptr;
    auto& d = distances.local();
    if (!d) {
      std::lock_guard<std::mutex> lock(distance_mutex);
      d = make_distance();
    }
    return d.get();
  }
};

LocalEvaluator::LocalEvaluator(WorldFactory factory, EpisodeSettings settings, int threads, DistanceFactory distance)
    : impl_(std::make_unique<Impl>(std::move(factory), settings, threads, std::move(distance))) {}

LocalEvaluator::~LocalEvaluator() = default;

std::vector<std::vector<EpisodeSample>> LocalEvaluator::evaluate(const EvaluationBatch& batch,
                                                                 const std::function<bool()>& cancel) {
  // Flatten to (task, episode) jobs so a batch with few genomes and many episodes still spreads.
  struct Job {
    std::size_t task;
    std::uint32_t k;
  };
  std::vector<Job> jobs;
  std::vector<std::vector<EpisodeSample>> out(batch.tasks.size());
  std::vector<std::uint64_t> hashes(batch.tasks.size());
  for (std::size_t t = 0; t < batch.tasks.size(); ++t) {
    out[t].resize(batch.tasks[t].episodes);
    hashes[t] = batch.common_draws ? 0 : sim::stable_hash(batch.tasks[t].genome);
    for (std::uint32_t k = 0; k < batch.tasks[t].episodes; ++k) jobs.push_back({t, k});
  }
  std::atomic<bool> cut{false};  // an episode the cancel ended part-way: the batch has no result
  const bool finished = impl_->pool.run(
      jobs.size(),
      [&](std::size_t j, sim::EpisodeWorld& world) {
        const Job& job = jobs[j];
        const EvaluationTask& task = batch.tasks[job.task];
        const EpisodeSettings& s = impl_->settings;
        const std::uint64_t k = task.first_episode + job.k;
        sim::EpisodeOptions options =
            s.options(batch.common_draws && batch.run_seeds ? sim::episode_seed(batch.run_seed, k)
                                                            : sim::episode_seed(batch.run_seed, hashes[job.task], k));
        // Ctrl-C must not wait for an episode to end: a physics one runs for seconds, and a
        // symbolic one may run max_ticks (up to a billion) ticks when its tree never ends. A
        // symbolic tick takes tens of nanoseconds, so that episode polls only every so often.
        if (cancel) {
          options.stop = cancel;
          if (world.symbolic() != nullptr) options.stop_interval = sim::kSymbolicStopInterval;
        }
        const sim::EpisodeResult r = s.run(task.tree, world, options);
        if (r.interrupted) {
          cut = true;
          return;
        }
        const bool goal_reached = r.unmet_goals.empty() && r.outcome != sim::Outcome::Error;
        double cost = r.cost + at_goal_without_success(r, goal_reached, s.weights);
        if (GoalDistance* measure = impl_->distance()) {
          const Distance d = (*measure)(world, r);
          cost += s.weights.per_unmet_goal * d.out_of_order_goals + s.distance_weight * d.relaxed_plan;
          // Parsimony among trees that reach the goal only: a node that does not change where an
          // episode ends (a guard, a Fallback round a Sequence) is a free, neutral step on the way
          // to the next goal, not a loss. Trees that reach the goal still pay per node.
          // Below the goal the plan's progress leads and the pose error only breaks its ties: a
          // step of the plan may carry a brick away from its goal pose first.
          if (!r.unmet_goals.empty())
            cost -= s.weights.per_node * static_cast<double>(task.tree.size()) +
                    (1.0 - s.pose_weight) * s.weights.per_millimetre * r.goal_error_mm;
        }
        out[job.task][job.k] = EpisodeSample{cost, r.outcome, r.ticks, goal_reached, r.cost};
      },
      cancel);
  if (!finished || cut) return {};
  return out;
}

// ---- CostStats

void CostStats::add(const EpisodeSample& s) {
  ++episodes;
  if (s.outcome == sim::Outcome::Success) ++successes;
  if (s.goal_reached) ++goals_reached;
  if (s.outcome == sim::Outcome::Timeout) ++timeouts;
  sum += s.cost;
  sum_squares += s.cost * s.cost;
  min = std::min(min, s.cost);
  max = std::max(max, s.cost);
}

double CostStats::stddev() const {
  if (episodes < 2) return 0.0;
  const double n = static_cast<double>(episodes);
  const double m = sum / n;
  return std::sqrt(std::max(0.0, (sum_squares - n * m * m) / (n - 1.0)));
}

bool CostStats::operator==(const CostStats& o) const {
  return episodes == o.episodes && successes == o.successes && goals_reached == o.goals_reached &&
         timeouts == o.timeouts && sum == o.sum && sum_squares == o.sum_squares && min == o.min && max == o.max &&
         generation == o.generation;
}

nlohmann::json to_json(const CostStats& s) {
  return nlohmann::json{{"episodes", s.episodes},
                        {"successes", s.successes},
                        {"goals_reached", s.goals_reached},
                        {"timeouts", s.timeouts},
                        {"sum", s.sum},
                        {"sum_squares", s.sum_squares},
                        {"min", s.min},
                        {"max", s.max},
                        {"generation", s.generation}};
}

CostStats cost_stats_from_json(const nlohmann::json& j) {
  CostStats s;
  s.episodes = j.at("episodes").get<std::uint64_t>();
  s.successes = j.at("successes").get<std::uint64_t>();
  s.goals_reached = j.at("goals_reached").get<std::uint64_t>();
  s.sum = j.at("sum").get<double>();
  s.sum_squares = j.at("sum_squares").get<double>();
  s.min = j.at("min").get<double>();
  s.max = j.at("max").get<double>();
  // Journals written before timeouts were counted have none: 0, as the figures of that time said.
  if (j.contains("timeouts")) s.timeouts = j.at("timeouts").get<std::uint64_t>();
  // Journals written before the cache had a bound have none (their runs never prune).
  if (j.contains("generation")) s.generation = j.at("generation").get<std::int64_t>();
  return s;
}

// ---- EvaluationCache

const CostStats* EvaluationCache::find(const std::string& genome) const {
  auto it = entries_.find(genome);
  return it == entries_.end() ? nullptr : &it->second;
}

CostStats& EvaluationCache::entry(const std::string& genome) {
  changed_.insert(genome);
  return entries_[genome];
}

std::vector<std::string> EvaluationCache::take_changes() {
  std::vector<std::string> out(changed_.begin(), changed_.end());
  changed_.clear();
  std::sort(out.begin(), out.end());
  return out;
}

nlohmann::json EvaluationCache::to_json() const {
  std::map<std::string, const CostStats*> sorted;
  for (const auto& [g, s] : entries_) sorted.emplace(g, &s);
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& [g, s] : sorted) {
    nlohmann::json e = ga::to_json(*s);
    e["genome"] = g;
    arr.push_back(std::move(e));
  }
  return arr;
}

EvaluationCache EvaluationCache::from_json(const nlohmann::json& j) {
  EvaluationCache c;
  for (const auto& e : j) c.restore(e.at("genome").get<std::string>(), cost_stats_from_json(e));
  return c;
}

}  // namespace btforge::ga
