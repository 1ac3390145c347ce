#include "btforge/ga/evolve.hpp"

#include <algorithm>
#include <chrono>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "btforge/bt/genome.hpp"
#include "btforge/bt/tree_parse.hpp"
#include "btforge/ga/checkpoint.hpp"
#include "btforge/ga/crossover.hpp"
#include "btforge/ga/mutation.hpp"
#include "btforge/ga/output.hpp"
#include "btforge/ga/random_genome.hpp"
#include "btforge/ga/selection.hpp"
#include "btforge/sim/seed.hpp"
#include "btforge/sim/symbolic_world.hpp"

namespace btforge::ga {

const char* to_string(EvolveStatus status) {
  switch (status) {
    case EvolveStatus::Finished: return "finished";
    case EvolveStatus::Interrupted: return "interrupted";
    case EvolveStatus::InvalidInput: return "invalid_input";
    case EvolveStatus::IoError: return "io_error";
  }
  return "?";
}

bool is_deterministic(const model::Disturbances& d) {
  return d.drop_probability == 0.0 && d.knock_probability == 0.0 && d.action_failure_probability == 0.0;
}

Problem make_problem(const model::Grounded& grounded, const model::Domain& domain, WorldFactory make_world,
                     const WorldChoice& world, EpisodeRunner run_episode) {
  Problem p;
  p.vocabulary = &grounded.vocabulary;
  p.task_hash = task_hash(grounded);
  p.make_world = std::move(make_world);
  p.weights = domain.cost;
  p.distance = relaxed_plan_distance(grounded);
  p.deterministic = world.name == "symbolic" && is_deterministic(world.disturbances);
  p.world = world;
  p.run_episode = std::move(run_episode);
  p.make_observer = [&grounded]() -> std::unique_ptr<sim::EpisodeWorld> {
    return std::make_unique<sim::SymbolicWorld>(grounded);
  };
  return p;
}

Problem symbolic_problem(const model::Grounded& grounded, const model::Domain& domain) {
  const double failure = domain.disturbances.action_failure_probability;
  // The symbolic world only knows random action failures; drops and knocks are physics.
  return make_problem(
      grounded, domain,
      [&grounded, failure]() -> std::unique_ptr<sim::EpisodeWorld> {
        auto w = std::make_unique<sim::SymbolicWorld>(grounded);
        w->set_action_failure_probability(failure);
        return w;
      },
      WorldChoice{"symbolic", model::Disturbances{0.0, 0.0, failure}});
}

namespace {
// The held-out rule: the best reaches the goal and succeeds at least as often, and costs less.
bool beats(const CostStats& b, const CostStats& p) {
  return b.goal_rate() >= p.goal_rate() && b.success_rate() >= p.success_rate() && b.mean() < p.mean();
}
}  // namespace

std::optional<bool> EvolveResult::beats_planner() const {
  if (!held_out_best || !held_out_planner) return std::nullopt;
  return beats(*held_out_best, *held_out_planner);
}

std::optional<bool> EvolveResult::beats_planner_until_goal() const {
  if (!held_out_goal_best || !held_out_goal_planner) return std::nullopt;
  return beats(*held_out_goal_best, *held_out_goal_planner);
}

bool EvolveResult::ranking_flips() const {
  const std::optional<bool> status = beats_planner(), goal = beats_planner_until_goal();
  return status && goal && *status != *goal;
}

const char* EvolveResult::held_out_winner() const {
  const std::optional<bool> beats = beats_planner();
  if (!beats) return nullptr;
  return *beats ? "best" : "planner";
}

std::uint64_t vocabulary_hash(const bt::Vocabulary& v) {
  std::string all;
  for (const auto& c : v.conditions()) all += "c:" + c.name + ";";
  for (const auto& a : v.actions()) all += "a:" + a.name + ";";
  return sim::stable_hash(all);
}

std::uint64_t task_hash(const model::Grounded& g) {
  // One part at a time, folded: a task of a million ground actions needs no string of all of it.
  std::uint64_t h = 0;
  std::string part;
  // Sorted: the same sets written in another order are the same task.
  const auto add = [&](const char* what, const std::vector<model::LiteralId>& literals) {
    std::vector<std::string_view> sorted;
    for (model::LiteralId l : literals) sorted.push_back(g.literal_name(l));
    std::sort(sorted.begin(), sorted.end());
    part += what;
    for (std::string_view name : sorted) (part += name) += ',';
    part += ';';
  };
  const auto fold = [&] {
    h = sim::mix_seed(h, sim::stable_hash(part));
    part.clear();
  };
  add("init:", g.init);
  add("goal:", g.goal);
  fold();
  for (const model::GroundAction& a : g.actions) {
    part += "action:" + a.name + ":" + std::to_string(a.cost) + ";";
    add("pre:", a.pre);
    add("add:", a.add);
    add("del:", a.del);
    for (const model::GroundEffect& e : a.conditional) {
      add("when:", e.condition);
      add("add:", e.add);
      add("del:", e.del);
    }
    fold();
  }
  return h;
}

namespace {

using Clock = std::chrono::steady_clock;

// The held-out episodes run in this many slices, each a progress step.
constexpr std::uint32_t kHeldOutSlices = 10;

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

class Engine {
 public:
  Engine(const Problem& problem, RunState& state, const RunOptions& options)
      : problem_(problem),
        s_(state),
        options_(options),
        started_(Clock::now()),
        last_sync_(started_),
        wall_base_(state.counters.wall_seconds) {}

  // Empty on success, else the reason (InvalidInput).
  std::string prepare() {
    if (!problem_.vocabulary) return "the problem has no vocabulary";
    if (!problem_.evaluator && !problem_.make_world) return "the problem has neither an evaluator nor a world factory";
    const auto errors = validate(s_.config);
    if (!errors.empty()) return errors.front();
    try {
      genes_ = GeneSet::from_vocabulary(*problem_.vocabulary, s_.config.control_nodes);
    } catch (const std::exception& e) {
      return e.what();
    }
    if (problem_.evaluator) {
      evaluator_ = problem_.evaluator;
    } else {
      EpisodeSettings settings;
      settings.weights = problem_.weights;
      settings.max_ticks = s_.config.max_ticks;
      settings.until = s_.config.until;
      settings.run_episode = problem_.run_episode;
      settings.distance_weight = s_.config.distance_weight;
      settings.pose_weight = s_.config.pose_weight;
      local_ = std::make_unique<LocalEvaluator>(problem_.make_world, settings, s_.config.threads, problem_.distance);
      evaluator_ = local_.get();
    }
    mutation_.p_add = s_.config.p_add;
    mutation_.p_delete = s_.config.p_delete;
    mutation_.p_control = s_.config.p_control;
    mutation_.p_up_node = s_.config.p_up_node;
    mutation_.p_guarded = s_.config.p_guarded;
    mutation_.p_subtree = s_.config.p_subtree;
    mutation_.p_front = s_.config.p_front;
    mutation_.p_prune = s_.config.p_prune;
    mutation_.p_observed = s_.config.p_observed;
    if (s_.config.p_observed > 0.0 && problem_.make_observer) {
      observer_ = problem_.make_observer();
      observer_->reset(0);
      for (const bt::Node& c : genes_.conditions) at_start_.push_back(observer_->evaluate(c.leaf));
      mutation_.made_true = [this](const bt::Tree& t) { return made_true(t); };
    }
    mutation_.prune_flattens = s_.config.prune_flattens;
    mutation_.switch_same_kind = s_.config.switch_same_kind;
    mutation_.attempts = s_.config.attempts;
    return {};
  }

  std::string genome_of(const bt::Tree& t) { return bt::to_genome(t, *problem_.vocabulary); }

  // The conditions false at the start and true at the end of the tree's clean symbolic episode (a
  // function of the tree alone, so the same on any thread count or rank layout).
  std::vector<bt::Node> made_true(const bt::Tree& t) {
    const std::string g = genome_of(t);
    if (auto it = made_true_.find(g); it != made_true_.end()) return it->second;
    sim::EpisodeOptions o;
    o.max_ticks = s_.config.max_ticks;
    o.until = s_.config.until;
    // A tree that never ends runs max_ticks (up to a billion) ticks here: a stop must cut it. A cut
    // episode observed nothing, and is not kept (the generation is abandoned anyway).
    o.stop = options_.stop;
    o.stop_interval = sim::kSymbolicStopInterval;
    if (sim::run_episode(t, *observer_, o, problem_.weights).interrupted) return {};
    std::vector<bt::Node> out;
    for (std::size_t i = 0; i < genes_.conditions.size(); ++i)
      if (!at_start_[i] && observer_->evaluate(genes_.conditions[i].leaf)) out.push_back(genes_.conditions[i]);
    if (made_true_.size() > 4096) made_true_.clear();
    return made_true_.emplace(g, std::move(out)).first->second;
  }

  // Empty string on success.
  std::string tree_of(const std::string& genome, bt::Tree& out) {
    if (auto it = trees_.find(genome); it != trees_.end()) {
      out = it->second;
      return {};
    }
    bt::GenomeParse p = bt::parse_genome(genome, *problem_.vocabulary);
    if (!p.ok()) return "genome '" + genome + "': " + p.errors.front().message;
    trees_.emplace(genome, p.tree);
    out = std::move(p.tree);
    return {};
  }

  const bt::Tree& remember(const std::string& genome, bt::Tree tree) {
    return trees_.emplace(genome, std::move(tree)).first->second;
  }

  static constexpr std::size_t kGiveUp = 20;

  // Initial population (generation 0, not yet evaluated). Empty on success.
  std::string initial_population() {
    const GaConfig& c = s_.config;
    const auto P = static_cast<std::size_t>(c.population());
    std::unordered_set<std::string> taken;
    auto add = [&](const bt::Tree& t) {
      std::string g = genome_of(t);
      if (!c.allow_identical && taken.count(g)) return false;
      taken.insert(g);
      remember(g, t);
      s_.population.push_back(std::move(g));
      return true;
    };
    auto fresh = [&](const bt::Tree& t) {
      return static_cast<int>(t.size()) >= c.min_length && (c.allow_identical || !taken.count(genome_of(t)));
    };
    if (c.from == Seeding::Random && c.keep_baseline) {
      // --from random --keep-baseline: a random population that always holds the planner's tree.
      if (!problem_.planner_tree) return "--keep-baseline needs the planner's tree";
      if (const std::string e = problem_.planner_tree->structure_error(); !e.empty())
        return "the planner's tree is invalid: " + e;
      add(*problem_.planner_tree);
      s_.baseline = s_.population.front();
    }
    if (c.from != Seeding::Random) {
      if (!problem_.planner_tree) return std::string("--from ") + to_string(c.from) + " needs the planner's tree";
      const bt::Tree& seed = *problem_.planner_tree;
      if (const std::string e = seed.structure_error(); !e.empty()) return "the planner's tree is invalid: " + e;
      add(seed);
      s_.baseline = s_.population.front();
      // The thesis's hot start: the planner's tree and mutants of it.
      const std::size_t seeded = c.from == Seeding::Planner ? P : std::max<std::size_t>(1, P / 2);
      // One tree has only so many distinct single mutants: once kGiveUp tries in a row find no new
      // one the rest comes from random genomes. Without this a large P from a small tree spent
      // 10 P tries of `attempts` mutations each (P = 12000: 26-55 s before generation 0 ran).
      std::size_t failed_in_a_row = 0;
      for (std::size_t tries = 0;
           s_.population.size() < seeded && tries < 10 * P && failed_in_a_row < kGiveUp && !stop_now(); ++tries) {
        Mutant m = mutate(seed, genes_, mutation_, s_.rng, fresh);
        failed_in_a_row = m.ok && add(m.tree) ? 0 : failed_in_a_row + 1;
      }
    }
    RandomGenomeSettings rs{c.start_length, c.p_control, 1000};
    // Likewise for random genomes: once kGiveUp in a row found nothing new within the attempts,
    // the space is exhausted and duplicates are taken at once.
    std::size_t duplicates_in_a_row = 0;
    while (s_.population.size() < P && !stop_now()) {
      bt::Tree t = random_genome(genes_, rs, s_.rng);
      const int attempts = duplicates_in_a_row < kGiveUp ? c.attempts : 1;
      for (int a = 1; a < attempts && !fresh(t); ++a) t = random_genome(genes_, rs, s_.rng);
      const bool added = add(t);
      duplicates_in_a_row = added ? 0 : duplicates_in_a_row + 1;
      if (!added) {  // no new genome within the attempts: allow a duplicate
        std::string g = genome_of(t);
        remember(g, t);
        s_.population.push_back(std::move(g));
      }
    }
    return {};
  }

  // The next generation's genomes (not evaluated): elites + crossovers + mutations.
  std::vector<std::string> breed() {
    const GaConfig& c = s_.config;
    std::vector<double> costs;
    for (const auto& g : s_.population) costs.push_back(s_.fitness_of(g));
    std::vector<bt::Tree> parents(s_.population.size());
    for (std::size_t i = 0; i < parents.size(); ++i) tree_of(s_.population[i], parents[i]);

    std::unordered_set<std::string> taken(s_.population.begin(), s_.population.end());
    std::vector<std::string> next;
    auto fresh = [&](const bt::Tree& t) {
      return static_cast<int>(t.size()) >= c.min_length && (c.allow_identical || !taken.count(genome_of(t)));
    };
    auto long_enough = [&](const bt::Tree& t) { return static_cast<int>(t.size()) >= c.min_length; };
    auto push = [&](const bt::Tree& t) {
      std::string g = genome_of(t);
      taken.insert(g);
      remember(g, t);
      next.push_back(std::move(g));
    };
    auto push_mutant = [&](const bt::Tree& parent) {
      Mutant m = mutate(parent, genes_, mutation_, s_.rng, fresh);
      if (!m.ok) m = mutate(parent, genes_, mutation_, s_.rng, long_enough);  // identical is better than nothing
      if (!m.ok) m.tree = random_genome(genes_, {c.start_length, c.p_control, 1000}, s_.rng);
      push(m.tree);
    };

    for (std::size_t i : elitist_selection(costs, static_cast<std::size_t>(c.elites))) {
      next.push_back(s_.population[i]);
    }
    const std::size_t co = static_cast<std::size_t>(c.crossovers);
    if (co > 0) {
      const std::size_t pairs = (co + 1) / 2;
      const auto chosen = select_parents(c.selection, costs, 2 * pairs, s_.rng);
      std::size_t made = 0;
      for (std::size_t k = 0; k < pairs && !stop_now(); ++k) {
        const bt::Tree& x = parents[chosen[2 * k]];
        const bt::Tree& y = parents[chosen[2 * k + 1]];
        auto offspring = crossover(x, y, s_.rng, c.attempts, [&](const bt::Tree& a, const bt::Tree& b) {
          return fresh(a) && fresh(b) && (c.allow_identical || genome_of(a) != genome_of(b));
        });
        // As the thesis's code: a pair with no acceptable crossover is mutated instead.
        if (offspring) {
          push(offspring->first);
          if (++made < co) {
            push(offspring->second);
            ++made;
          }
        } else {
          push_mutant(x);
          if (++made < co) {
            push_mutant(y);
            ++made;
          }
        }
      }
    }
    const auto chosen = select_parents(c.selection, costs, static_cast<std::size_t>(c.mutations), s_.rng);
    for (std::size_t i : chosen) {
      if (stop_now()) break;  // the caller sees the flag and abandons the generation
      push_mutant(parents[i]);
    }

    if (c.keep_baseline && s_.baseline && std::find(next.begin(), next.end(), *s_.baseline) == next.end() &&
        next.size() > static_cast<std::size_t>(c.elites)) {
      // The last offspring gives its place to the baseline, so P stays P (elites are kept).
      next.back() = *s_.baseline;
    }
    return next;
  }

  // Evaluates what the cache cannot answer. `offspring[i]` says whether genomes[i] counts for
  // cache hits. false when cancelled (the state's cache and counters are untouched then).
  bool evaluate(const std::vector<std::string>& genomes, const std::vector<bool>& offspring) {
    const GaConfig& c = s_.config;
    const std::uint64_t per_eval = s_.deterministic ? 1 : static_cast<std::uint64_t>(c.episodes);
    const std::uint64_t cap = s_.deterministic ? 1 : static_cast<std::uint64_t>(c.episode_cap());
    EvaluationBatch batch;
    batch.run_seed = c.seed;
    if (!s_.deterministic) {
      // Every tree evaluated in a generation meets the same episodes, the generation's own: a
      // ranking by luck of the draw needs one tree to have met easier episodes than another.
      // Re-evaluations in later generations add fresh draws.
      batch.common_draws = true;
      batch.run_seed = sim::mix_seed(c.seed, static_cast<std::uint64_t>(s_.generation + 1));
    }
    std::unordered_set<std::string> requested;
    std::uint64_t hits = 0;
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      const std::string& g = genomes[i];
      if (requested.count(g)) {
        if (offspring[i]) ++hits;
        continue;
      }
      const CostStats* known = s_.cache.find(g);
      const std::uint64_t have = known ? known->episodes : 0;
      const std::uint64_t need = have == 0 ? per_eval : (have < cap ? std::min(per_eval, cap - have) : 0);
      if (need == 0) {
        if (offspring[i]) ++hits;
        continue;
      }
      EvaluationTask task;
      task.genome = g;
      if (tree_of(g, task.tree).size()) continue;  // cannot happen: every genome came from a tree
      task.first_episode = batch.common_draws ? 0 : have;
      task.episodes = static_cast<std::uint32_t>(need);
      batch.tasks.push_back(std::move(task));
      requested.insert(g);
    }
    if (!batch.tasks.empty()) {
      const auto results = evaluator_->evaluate(batch, options_.stop);
      if (results.size() != batch.tasks.size()) return false;
      for (std::size_t t = 0; t < batch.tasks.size(); ++t) {
        CostStats& entry = s_.cache.entry(batch.tasks[t].genome);
        for (const EpisodeSample& sample : results[t]) entry.add(sample);
        entry.generation = s_.generation + 1;  // the generation being evaluated
        s_.counters.episodes += results[t].size();
        ++s_.counters.evaluations;
      }
    }
    s_.counters.cache_hits += hits;
    return true;
  }

  void record_generation() {
    std::vector<double> costs;
    std::size_t best_i = 0;
    for (std::size_t i = 0; i < s_.population.size(); ++i) {
      costs.push_back(s_.cost_of(s_.population[i]));
      if (s_.fitness_of(s_.population[i]) < s_.fitness_of(s_.population[best_i])) best_i = i;
    }
    const std::string& champion = s_.population[best_i];
    // Best so far, by the current estimates (in a disturbed world they move as episodes add up).
    if (s_.best.empty() || s_.fitness_of(champion) < s_.fitness_of(s_.best)) s_.best = champion;
    s_.counters.wall_seconds = wall_base_ + std::chrono::duration<double>(Clock::now() - started_).count();
    GenerationStats row;
    row.generation = s_.generation;
    row.best = costs[best_i];
    row.median = median_of(costs);
    double sum = 0.0;
    for (double x : costs) sum += x;
    row.mean = sum / static_cast<double>(costs.size());
    row.evaluations = s_.counters.evaluations;
    row.cache_hits = s_.counters.cache_hits;
    row.episodes = s_.counters.episodes;
    row.wall_seconds = s_.counters.wall_seconds;
    row.best_genome = champion;
    s_.history.push_back(row);
  }

  bool stop_now() const { return options_.stop && options_.stop(); }

  // Memory does not grow with generations: the cache keeps its bound (RunState::prune_cache) and
  // parsed trees are kept for the population only (any other is parsed again from its genome).
  void forget_old() {
    s_.prune_cache();
    if (trees_.size() > 4 * s_.population.size()) {
      const std::unordered_set<std::string> keep(s_.population.begin(), s_.population.end());
      for (auto it = trees_.begin(); it != trees_.end();) it = keep.count(it->first) ? std::next(it) : trees_.erase(it);
    }
  }

  // Runs generations until config.generations are done. Empty status text = finished.
  EvolveStatus run(std::string& message) {
    if (s_.generation < 0) {
      if (std::string e = initial_population(); !e.empty()) {
        message = e;
        return EvolveStatus::InvalidInput;
      }
      if (stop_now()) return EvolveStatus::Interrupted;  // generation 0 not complete: nothing to keep
      if (!evaluate(s_.population, std::vector<bool>(s_.population.size(), true))) return EvolveStatus::Interrupted;
      s_.generation = 0;
      record_generation();
      forget_old();
      if (EvolveStatus st = after_generation(message); st != EvolveStatus::Finished) return st;
    }
    while (s_.generation + 1 < s_.config.generations) {
      if (stop_now()) return EvolveStatus::Interrupted;
      // A generation abandoned half-way must leave the state as the last checkpoint has it.
      const Rng before = s_.rng;
      std::vector<std::string> next = breed();
      if (stop_now()) {
        s_.rng = before;
        return EvolveStatus::Interrupted;
      }
      const auto elites = static_cast<std::size_t>(s_.config.elites);
      std::vector<bool> offspring(next.size(), true);
      for (std::size_t i = 0; i < next.size(); ++i)
        if (i < elites || (s_.baseline && next[i] == *s_.baseline && i + 1 == next.size() && s_.config.keep_baseline))
          offspring[i] = false;
      if (!evaluate(next, offspring)) {
        s_.rng = before;
        return EvolveStatus::Interrupted;
      }
      s_.population = std::move(next);
      ++s_.generation;
      record_generation();
      forget_old();
      if (EvolveStatus st = after_generation(message); st != EvolveStatus::Finished) return st;
    }
    return EvolveStatus::Finished;
  }

  EvolveStatus after_generation(std::string& message) {
    if (!options_.out_dir.empty()) {
      const auto now = Clock::now();
      const bool sync = std::chrono::duration<double>(now - last_sync_).count() >= options_.sync_seconds;
      if (sync) last_sync_ = now;
      if (std::string e = save_checkpoint(options_.out_dir, s_, sync); !e.empty()) {
        message = e;
        return EvolveStatus::IoError;
      }
    }
    if (options_.progress) options_.progress(s_.history.back());
    return EvolveStatus::Finished;
  }

  EvolveResult result(EvolveStatus status, std::string message) {
    EvolveResult r;
    r.status = status;
    r.message = std::move(message);
    r.config = s_.config;
    r.deterministic = s_.deterministic;
    r.generations = s_.generation + 1;
    r.counters = s_.counters;
    r.history = s_.history;
    std::string best = s_.best;
    if (s_.baseline) {
      r.planner_genome = s_.baseline;
      bt::Tree planner;
      if (tree_of(*s_.baseline, planner).empty()) r.planner_nodes = planner.size();
      if (const CostStats* st = s_.cache.find(*s_.baseline)) {
        r.planner_cost = st->mean();
        r.planner_stats = *st;
      }
      // Never worse than the seed: with estimates that moved, fall back to it.
      if (!best.empty() && s_.fitness_of(*s_.baseline) < s_.fitness_of(best)) best = *s_.baseline;
    }
    if (!best.empty()) {
      r.best_genome = best;
      tree_of(best, r.best);
      if (const CostStats* st = s_.cache.find(best)) r.best_stats = *st;
      r.best_cost = r.best_stats.mean();
    }
    return r;
  }

  // The final figures of the run's best and the planner's tree: RunOptions::held_out_episodes
  // episodes the run never used in a disturbed world (1 in a deterministic one, where every
  // episode is the same), the same draws for both, seeded as `btforge run --seed held_out_seed`
  // seeds its episodes, and their costs as that command reports them (without the GA's terms).
  // Run in slices, for the progress callback: episode k's seed depends on k alone, so the figures
  // are those of one batch. Their wall time goes into the result's counters.
  void held_out(EvolveResult& r) {
    const std::uint32_t episodes = std::min(options_.held_out_episodes, s_.deterministic ? 1u : ~0u);
    if (r.best_genome.empty() || episodes == 0) return;
    const Clock::time_point start = Clock::now();
    // Also when Ctrl-C cuts them short: the wall time is what the run took.
    const auto account = [&] {
      r.held_out_seconds = std::chrono::duration<double>(Clock::now() - start).count();
      r.counters.wall_seconds += r.held_out_seconds;
    };
    std::vector<EvaluationTask> trees{{r.best_genome, r.best, 0, 0}};
    if (r.planner_genome) {
      bt::Tree planner;
      if (tree_of(*r.planner_genome, planner).empty()) trees.push_back({*r.planner_genome, planner, 0, 0});
    }
    const std::uint64_t seed = sim::mix_seed(s_.config.seed, sim::stable_hash("held-out episodes"));
    // Under until status, the same episodes again until goal (run's default), on an evaluator of
    // its own: the ranking a robot that retries sees may differ (docs/user-guide.md).
    std::unique_ptr<LocalEvaluator> goal_evaluator;
    if (s_.config.until != sim::Until::Goal && problem_.make_world) {
      EpisodeSettings settings;
      settings.weights = problem_.weights;
      settings.max_ticks = s_.config.max_ticks;
      settings.until = sim::Until::Goal;
      settings.run_episode = problem_.run_episode;
      goal_evaluator = std::make_unique<LocalEvaluator>(problem_.make_world, settings, s_.config.threads);
    }
    const std::uint64_t total = goal_evaluator ? 2ull * episodes : episodes;
    if (options_.held_out_progress) options_.held_out_progress(0, total);
    // Empty when a stop cut it short.
    auto run = [&](Evaluator& evaluator, std::uint64_t done_before) {
      std::vector<std::vector<EpisodeSample>> samples(trees.size());
      const std::uint32_t slice = std::max(1u, (episodes + kHeldOutSlices - 1) / kHeldOutSlices);
      for (std::uint32_t first = 0; first < episodes; first += slice) {
        EvaluationBatch batch;
        batch.run_seed = seed;
        batch.common_draws = true;
        batch.run_seeds = true;
        for (EvaluationTask t : trees) {
          t.first_episode = first;
          t.episodes = std::min(slice, episodes - first);
          batch.tasks.push_back(std::move(t));
        }
        // Ctrl-C here (2 x 200 physics episodes take minutes) skips the held-out figures: the
        // run's results are still written, without them.
        auto results = evaluator.evaluate(batch, options_.stop);
        if (results.size() != batch.tasks.size()) return std::vector<std::vector<EpisodeSample>>{};
        for (std::size_t t = 0; t < results.size(); ++t)
          samples[t].insert(samples[t].end(), results[t].begin(), results[t].end());
        if (options_.held_out_progress)
          options_.held_out_progress(done_before + first + batch.tasks[0].episodes, total);
      }
      return samples;
    };
    auto stats = [](const std::vector<EpisodeSample>& samples) {
      CostStats s;
      for (EpisodeSample e : samples) {
        e.cost = e.run_cost;
        s.add(e);
      }
      return s;
    };
    const auto samples = run(*evaluator_, 0);
    if (samples.empty()) return account();
    std::vector<std::vector<EpisodeSample>> goal_samples;
    if (goal_evaluator) {
      goal_samples = run(*goal_evaluator, episodes);
      if (goal_samples.empty()) return account();
    }
    r.held_out_seed = seed;
    r.held_out_best = stats(samples[0]);
    if (samples.size() > 1) r.held_out_planner = stats(samples[1]);
    if (!goal_samples.empty()) {
      r.held_out_goal_best = stats(goal_samples[0]);
      if (goal_samples.size() > 1) r.held_out_goal_planner = stats(goal_samples[1]);
    }
    account();
  }

  // The final checkpoint, fsync'ed. Empty on success.
  std::string final_save() {
    if (options_.out_dir.empty() || s_.generation < 0) return {};
    return save_checkpoint(options_.out_dir, s_, true);
  }

 private:
  const Problem& problem_;
  RunState& s_;
  const RunOptions& options_;
  Clock::time_point started_;
  Clock::time_point last_sync_;
  double wall_base_;
  GeneSet genes_;
  MutationSettings mutation_;
  std::unique_ptr<LocalEvaluator> local_;
  Evaluator* evaluator_ = nullptr;
  std::unordered_map<std::string, bt::Tree> trees_;
  std::unique_ptr<sim::EpisodeWorld> observer_;
  std::vector<bool> at_start_;
  std::unordered_map<std::string, std::vector<bt::Node>> made_true_;
};

EvolveResult run_engine(const Problem& problem, RunState& state, const RunOptions& options) {
  Engine engine(problem, state, options);
  if (std::string e = engine.prepare(); !e.empty()) {
    EvolveResult r;
    r.status = EvolveStatus::InvalidInput;
    r.message = e;
    r.config = state.config;
    return r;
  }
  std::string message;
  EvolveStatus status = engine.run(message);
  if (status != EvolveStatus::InvalidInput && status != EvolveStatus::IoError) {
    if (std::string e = engine.final_save(); !e.empty()) {
      status = EvolveStatus::IoError;
      message = e;
    }
  }
  EvolveResult r = engine.result(status, message);
  r.task = options.task;
  if (status == EvolveStatus::Finished) engine.held_out(r);
  if (!options.out_dir.empty() && status != EvolveStatus::InvalidInput && state.generation >= 0) {
    if (std::string e = write_outputs(options.out_dir, r, *problem.vocabulary);
        !e.empty() && r.status != EvolveStatus::IoError) {
      r.status = EvolveStatus::IoError;
      r.message = e;
    }
  }
  return r;
}

}  // namespace

EvolveResult evolve(const Problem& problem, const GaConfig& config, const RunOptions& options) {
  RunState state;
  state.config = config;
  state.deterministic = problem.deterministic;
  state.world = problem.world;
  state.held_out_episodes = options.held_out_episodes;
  state.rng.reseed(config.seed);
  if (problem.vocabulary) state.vocabulary_hash = vocabulary_hash(*problem.vocabulary);
  state.task_hash = problem.task_hash;
  return run_engine(problem, state, options);
}

EvolveResult resume(const Problem& problem, const std::string& dir, const RunOptions& options,
                    const ResumeOverrides& overrides) {
  CheckpointLoad load = load_checkpoint(dir);
  if (!load.state) {
    EvolveResult r;
    r.status = EvolveStatus::InvalidInput;
    r.message = load.error;
    return r;
  }
  RunState& state = *load.state;
  if (!problem.vocabulary || state.vocabulary_hash != vocabulary_hash(*problem.vocabulary)) {
    EvolveResult r;
    r.status = EvolveStatus::InvalidInput;
    r.message = dir + ": the checkpoint was made for a domain with other leaves";
    r.config = state.config;
    return r;
  }
  if (state.task_hash != 0 && problem.task_hash != 0 && state.task_hash != problem.task_hash) {
    EvolveResult r;
    r.status = EvolveStatus::InvalidInput;
    r.message = dir +
                ": the checkpoint was made for another task (the same leaves, but another init, goal, "
                "action or cost): start a new run for the edited domain";
    r.config = state.config;
    return r;
  }
  // Genomes that do not parse (or are not in canonical form) would crash or silently change the
  // run: the checkpoint is damaged.
  auto not_a_genome = [&](const std::string& g) {
    const bt::GenomeParse p = bt::parse_genome(g, *problem.vocabulary);
    return !p.ok() || bt::to_genome(p.tree, *problem.vocabulary) != g;
  };
  std::string bad;
  for (const std::string& g : state.population)
    if (bad.empty() && not_a_genome(g)) bad = g;
  if (bad.empty() && not_a_genome(state.best)) bad = state.best;
  if (bad.empty() && state.baseline && not_a_genome(*state.baseline)) bad = *state.baseline;
  if (!bad.empty()) {
    EvolveResult r;
    r.status = EvolveStatus::InvalidInput;
    r.message = "checkpoint damaged: " + dir + "/" + kCheckpointFile + ": " + bt::shown_token(bad) +
                " is not a genome of this domain";
    r.config = state.config;
    return r;
  }
  if (problem.world && state.world && *problem.world != *state.world) {
    EvolveResult r;
    r.status = EvolveStatus::InvalidInput;
    r.message =
        dir + ": the checkpoint's run is in " + to_string(*state.world) + ", not in " + to_string(*problem.world);
    r.config = state.config;
    return r;
  }
  if (!state.world) state.world = problem.world;  // the rest of the run is in this one
  if (overrides.threads) state.config.threads = *overrides.threads;
  if (overrides.generations) state.config.generations = *overrides.generations;
  RunOptions opts = options;
  if (opts.out_dir.empty()) opts.out_dir = dir;
  // The final check is the run's, as its episodes are; a checkpoint without it takes the caller's.
  if (state.held_out_episodes)
    opts.held_out_episodes = *state.held_out_episodes;
  else
    state.held_out_episodes = opts.held_out_episodes;
  return run_engine(problem, state, opts);
}

}  // namespace btforge::ga
