#include "btforge/ga/output.hpp"

#include <filesystem>

#include "btforge/bt/genome.hpp"
#include "btforge/bt/tree_file.hpp"
#include "btforge/bt/xml.hpp"
#include "btforge/io/atomic_file.hpp"
#include "btforge/io/text.hpp"

namespace btforge::ga {
namespace {

// nlohmann writes the shortest round-trip representation of a double.
std::string number(double x) { return nlohmann::json(x).dump(); }

std::string in_dir(const std::string& dir, const char* name) { return (std::filesystem::path(dir) / name).string(); }

}  // namespace

std::string generations_csv(const std::vector<GenerationStats>& history) {
  std::string out = "generation,best,median,mean,evaluations,cache_hits,episodes,wall_seconds\n";
  for (const auto& g : history) {
    out += std::to_string(g.generation) + "," + number(g.best) + "," + number(g.median) + "," + number(g.mean) + "," +
           std::to_string(g.evaluations) + "," + std::to_string(g.cache_hits) + "," + std::to_string(g.episodes) + "," +
           number(g.wall_seconds) + "\n";
  }
  return out;
}

namespace {
nlohmann::json held_out(const CostStats& s) {
  return {{"cost", s.mean()},
          {"goal_rate", s.goal_rate()},
          {"success_rate", s.success_rate()},
          {"episodes", s.episodes},
          {"timeouts", s.timeouts}};
}
template <typename T>
nlohmann::json or_null(const std::optional<T>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}
}  // namespace

std::string planner_absent_reason(const EvolveResult& r) {
  if (r.planner_genome) return {};
  if (r.config.from == Seeding::Random && !r.config.keep_baseline)
    return "not run: --from random starts without the planner's tree (--keep-baseline runs the planner and keeps "
           "its tree in every generation; compare runs both)";
  return "the planner gave no tree for this task";
}

nlohmann::json summary_json(const EvolveResult& r) {
  nlohmann::json j{
      {"status", to_string(r.status)},
      // The GA's figure (its fitness: the cost plus its own terms); best_cost and planner_cost
      // are the same numbers under their older names. The costs `btforge run` prints are in
      // held_out_best and held_out_planner.
      {"best_fitness", r.best_cost},
      {"best_cost", r.best_cost},
      {"best_genome", r.best_genome},
      {"best_nodes", r.best.size()},
      {"best_episodes", r.best_stats.episodes},
      {"best_success_rate", r.best_stats.success_rate()},
      {"best_goal_rate", r.best_stats.goal_rate()},
      {"best_cost_stddev", r.best_stats.stddev()},
      {"best_timeouts", r.best_stats.timeouts},
      {"planner_fitness", or_null(r.planner_cost)},
      {"planner_cost", or_null(r.planner_cost)},
      {"planner_nodes", r.planner_genome ? nlohmann::json(r.planner_nodes) : nlohmann::json(nullptr)},
      {"planner_genome", r.planner_genome ? nlohmann::json(*r.planner_genome) : nlohmann::json(nullptr)},
      {"planner_episodes", r.planner_stats ? nlohmann::json(r.planner_stats->episodes) : nlohmann::json(nullptr)},
      {"planner_goal_rate", r.planner_stats ? nlohmann::json(r.planner_stats->goal_rate()) : nlohmann::json(nullptr)},
      {"planner_success_rate",
       r.planner_stats ? nlohmann::json(r.planner_stats->success_rate()) : nlohmann::json(nullptr)},
      {"planner_timeouts", r.planner_stats ? nlohmann::json(r.planner_stats->timeouts) : nlohmann::json(nullptr)},
      {"held_out_episodes", r.held_out_best ? nlohmann::json(r.held_out_best->episodes) : nlohmann::json(nullptr)},
      {"held_out_seed", r.held_out_best ? nlohmann::json(r.held_out_seed) : nlohmann::json(nullptr)},
      {"held_out_best", r.held_out_best ? held_out(*r.held_out_best) : nlohmann::json(nullptr)},
      {"held_out_planner", r.held_out_planner ? held_out(*r.held_out_planner) : nlohmann::json(nullptr)},
      {"held_out_policy", sim::to_string(r.config.until)},
      {"held_out_goal_best", r.held_out_goal_best ? held_out(*r.held_out_goal_best) : nlohmann::json(nullptr)},
      {"held_out_goal_planner", r.held_out_goal_planner ? held_out(*r.held_out_goal_planner) : nlohmann::json(nullptr)},
      {"beats_planner", or_null(r.beats_planner())},
      {"beats_planner_until_goal", or_null(r.beats_planner_until_goal())},
      {"ranking_flips", r.ranking_flips()},
      // Why the planner_* and held_out_planner figures are null, null when they are not.
      {"planner_absent_reason", r.planner_genome ? nlohmann::json(nullptr) : nlohmann::json(planner_absent_reason(r))},
      {"held_out_winner", r.held_out_winner() ? nlohmann::json(r.held_out_winner()) : nlohmann::json(nullptr)},
      {"held_out_seconds", r.held_out_seconds},
      {"generations", r.generations},
      {"evaluations", r.counters.evaluations},
      {"cache_hits", r.counters.cache_hits},
      {"episodes", r.counters.episodes},
      {"wall_seconds", r.counters.wall_seconds},
      {"deterministic", r.deterministic},
      {"config", to_json(r.config)},
  };
  if (r.best_genome.empty()) {
    // Nothing was evaluated (interrupted before generation 0 was complete): no best to report.
    for (const char* key : {"best_fitness", "best_cost", "best_genome", "best_nodes", "best_episodes",
                            "best_success_rate", "best_goal_rate", "best_cost_stddev", "best_timeouts"})
      j[key] = nullptr;
  }
  if (!r.message.empty()) j["message"] = r.message;
  if (r.task.is_object())
    for (auto it = r.task.begin(); it != r.task.end(); ++it) j[it.key()] = it.value();
  return j;
}

std::string write_generations_csv(const std::string& path, const std::vector<GenerationStats>& history) {
  return io::write_file_atomically(path, generations_csv(history));
}

std::string write_best_genome(const std::string& path, const EvolveResult& result) {
  return io::write_file_atomically(path, result.best_genome + "\n");
}

std::string write_best_xml(const std::string& path, const EvolveResult& result, const bt::Vocabulary& vocabulary) {
  if (result.best.empty()) return "no best tree to write to " + path;
  // Refused rather than written unreadable (best.genome holds the tree either way).
  if (std::string p = bt::write_problem(result.best, bt::TreeFormat::Xml); !p.empty()) return path + ": " + p;
  return io::write_file_atomically(path, bt::to_btcpp_xml(result.best, vocabulary));
}

std::string write_summary_json(const std::string& path, const EvolveResult& result) {
  return io::write_file_atomically(path, io::dump_json(summary_json(result), 2) + "\n");
}

namespace {
// DIR/STEM.genome and, unless the tree is deeper than XML reads back, DIR/STEM.xml (else a stale
// one goes: the genome holds the tree either way).
std::string write_tree_files(const std::string& dir, const std::string& stem, const std::string& genome,
                             const bt::Tree& tree, const bt::Vocabulary& vocabulary) {
  const std::string xml = in_dir(dir, (stem + ".xml").c_str());
  if (std::string e = io::write_file_atomically(in_dir(dir, (stem + ".genome").c_str()), genome + "\n"); !e.empty())
    return e;
  if (!bt::write_problem(tree, bt::TreeFormat::Xml).empty()) {
    std::error_code ec;
    std::filesystem::remove(xml, ec);
    return {};
  }
  return io::write_file_atomically(xml, bt::to_btcpp_xml(tree, vocabulary));
}
}  // namespace

std::string write_outputs(const std::string& dir, const EvolveResult& result, const bt::Vocabulary& vocabulary) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create directory " + dir + ": " + ec.message();
  if (std::string e = write_generations_csv(in_dir(dir, "generations.csv"), result.history); !e.empty()) return e;
  if (!result.best.empty())
    if (std::string e = write_tree_files(dir, "best", result.best_genome, result.best, vocabulary); !e.empty())
      return e;
  // The planner's tree beside the best: the held-out episodes may find it the better one
  // (summary.json's held_out_winner).
  const bt::GenomeParse planner =
      result.planner_genome ? bt::parse_genome(*result.planner_genome, vocabulary) : bt::GenomeParse{};
  if (result.planner_genome && planner.ok()) {
    if (std::string e = write_tree_files(dir, "planner", *result.planner_genome, planner.tree, vocabulary); !e.empty())
      return e;
  } else {
    for (const char* f : {"planner.genome", "planner.xml"}) std::filesystem::remove(in_dir(dir, f), ec);
  }
  return write_summary_json(in_dir(dir, "summary.json"), result);
}

}  // namespace btforge::ga
