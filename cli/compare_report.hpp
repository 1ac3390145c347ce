#pragma once
// What `btforge compare` writes, built from a plain data struct by pure functions (no I/O, no
// clock), so tests can check the report, CSV, JSON and gnuplot text without running anything.
//
// Methods: "planner" (PA-BT, run once: it is deterministic), "ga_seeded" (the GA started from the
// planner's tree) and "ga_random" (the GA started from random trees). Every final tree is
// evaluated on the same N episode seeds, so the figures are paired across methods.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace btforge::cli::compare {

// 3: `domain` is the domain's name, as in every JSON output, and a PDDL task adds `problem` and
// `problem_file` (2 gave "domain/problem" in `domain`).
inline constexpr const char* kSchema = "btforge.compare/3";
inline constexpr const char* kMethods[] = {"planner", "ga_seeded", "ga_random"};

// One row of the GA's per-generation log (ga::GenerationStats), cumulative episodes included.
struct GenerationPoint {
  int generation = 0;
  std::uint64_t episodes = 0;  // cumulative since the start of the run
  double best = 0.0;           // best cost in the population, by the GA's own estimate
  double median = 0.0;
};

// One method's final tree from one run, and its figures over the N evaluation episodes.
struct MethodRun {
  std::string method;                 // one of kMethods
  int run = 0;                        // 0..R-1 (the planner: 0)
  std::optional<std::uint64_t> seed;  // the GA run's seed; none for the planner
  std::string genome;
  std::size_t nodes = 0;
  std::size_t episodes = 0;                // evaluation episodes
  std::size_t successes = 0;               // the tree returned Success
  std::size_t goals_reached = 0;           // every goal literal held at the end
  double cost = 0.0;                       // mean cost over the evaluation episodes
  std::optional<double> ticks_to_success;  // mean ticks of the successful episodes
  std::size_t timeouts = 0;                // evaluation episodes that ended at the tick limit
  double wall_seconds = 0.0;               // planning time, or the GA run's wall time
  // GA only.
  std::optional<double>
      ga_fitness;  // the GA's fitness of its best tree (its figure: the cost plus its own terms), from its own episodes
  int generations = 0;
  std::uint64_t evaluations = 0;
  std::uint64_t ga_episodes = 0;  // episodes the GA ran (its budget)
  // Of the best tree's fitness episodes (ga::CostStats): how many there were, how many timed out.
  std::uint64_t ga_fitness_episodes = 0, ga_timeouts = 0;
  std::vector<GenerationPoint> history;

  double success_rate() const {
    return episodes ? static_cast<double>(successes) / static_cast<double>(episodes) : 0.0;
  }
  double goal_rate() const {
    return episodes ? static_cast<double>(goals_reached) / static_cast<double>(episodes) : 0.0;
  }
};

struct Comparison {
  // The task as cli::task_json names it; problem and problem_file are empty for a YAML task.
  std::string domain, problem, domain_file, problem_file, world;
  std::string task() const { return problem.empty() ? domain : domain + "/" + problem; }  // cli::task_label
  double drop_probability = 0.0, knock_probability = 0.0, action_failure_probability = 0.0;
  std::uint64_t seed = 1;             // --seed
  std::uint64_t evaluation_seed = 0;  // episode i of the evaluation: sim::episode_seed(evaluation_seed, i)
  int runs = 0;                       // R: runs of each GA variant
  int episodes = 0;                   // N: evaluation episodes per tree
  std::uint64_t max_ticks = 0;
  // The episode policy of the evaluation and of the GA's fitness episodes (cli::policy_name).
  std::string policy, ga_policy;
  int population = 0, generations = 0, ga_episodes_per_evaluation = 0;
  std::string selection;
  nlohmann::json ga_config;    // ga::to_json of the seeded run's configuration
  std::string planner_status;  // "solved", "unreachable", "gave_up" (planner::to_string)
  std::string planner_reason;  // empty when solved
  std::string planner_method;  // how the planner made its tree (planner::Result::method, plan --json's)
  double planner_seconds = 0.0;
  std::string cost_terms;          // what an episode's cost adds up (sim::cost_terms: action costs, per node, ...)
  std::vector<MethodRun> results;  // planner first (when solved), then per run: ga_seeded, ga_random
  std::vector<std::string> plots;  // file names written into DIR (empty when gnuplot failed)
};

// Order statistics of a sample: quartiles by linear interpolation between order statistics
// (Hyndman and Fan's type 7, numpy's default), so q1 = median = q3 for a single value.
struct Spread {
  std::size_t count = 0;
  double median = 0.0, q1 = 0.0, q3 = 0.0, min = 0.0, max = 0.0;
};
Spread spread(std::vector<double> values);
double quantile(std::vector<double> sorted_values, double p);  // sorted ascending, non-empty

// The rows of one method, in run order.
std::vector<const MethodRun*> rows_of(const Comparison& c, const std::string& method);
// "planner" -> "the planner's tree", ... (the planner's method is Comparison::planner_method)
const char* method_label(const std::string& method);

// The figures of each row by name, as the CSV, JSON and report use them. A row without a value
// (ticks to success when nothing succeeded; GA figures of the planner) has none.
struct Figure {
  const char* name;    // the CSV column / JSON key (in SI units: seconds, shares)
  const char* title;   // the report's column heading
  int decimals;        // digits after the point in the report's summary
  int row_decimals;    // ... and in its per-run rows
  double scale;        // the report shows scale x value (100 for %, 1000 for ms)
  const char* suffix;  // "%" or ""
  std::optional<double> (*value)(const MethodRun&);
};
const std::vector<Figure>& summary_figures();  // cost, success_rate, goal_rate, nodes, ticks_to_success, wall_seconds

// What the tick limit did: "" when no episode reached it, else how many evaluation and fitness
// episodes ended there, with "raise --max-ticks" when most of some tree's did (one line, no
// newline; the report and compare's stdout print it).
std::string tick_limit_text(const Comparison& c);

// report.md: a summary table (median [q1-q3] over runs per method), one table per method with a
// row per run, and a legend of what was run.
std::string report_markdown(const Comparison& c);
// The summary table alone (markdown): a row per method that has runs, a column per summary
// figure, each cell "median [q1–q3]" ("–" when no run has the figure).
std::string summary_table(const Comparison& c);
// comparison.csv: header, then one row per method x run (columns in csv_columns()).
std::string comparison_csv(const Comparison& c);
const std::vector<std::string>& csv_columns();
// comparison.json (schema "btforge.compare/3", docs/file-formats.md "compare --out DIR").
nlohmann::json comparison_json(const Comparison& c);

// The GA variant's cost curve against cumulative episodes: each run's best cost is a step
// function of the episodes it has spent (its generation's best holds until the next generation;
// after its last generation it holds its final value); from the first point where every run has
// finished generation 0, at every breakpoint of any run, the curve gives the median, quartiles,
// min and max over all the variant's runs.
struct CurvePoint {
  double episodes = 0.0;
  double median = 0.0, q1 = 0.0, q3 = 0.0, min = 0.0, max = 0.0;
};
std::vector<CurvePoint> cost_curve(const Comparison& c, const std::string& method);
// Whitespace-separated columns "episodes median q1 q3 min max", drawn as steps: each breakpoint
// is written twice (the old value, then the new one) so `with lines` and `filledcurves` draw steps.
std::string curve_data(const std::vector<CurvePoint>& curve, const std::string& method);

// Names of the files in DIR.
inline constexpr const char* kReportFile = "report.md";
inline constexpr const char* kCsvFile = "comparison.csv";
inline constexpr const char* kJsonFile = "comparison.json";
inline constexpr const char* kPlotBase = "cost_vs_episodes";
std::string curve_file(const std::string& method);  // "curve_ga_seeded.dat"
inline constexpr const char* kScriptFile = "cost_vs_episodes.gp";

// The gnuplot script (pngcairo and svg terminals, relative file names: `cd DIR && gnuplot
// cost_vs_episodes.gp` redraws both pictures). `png_file` and `svg_file` may be set before the
// script runs to draw elsewhere. Lines and bands: the GA's own estimate (curve files). Points
// with error bars (inline data blocks): the final trees' cost on the evaluation episodes, median
// and IQR over runs, at the median episode budget. Dashed line: the planner's tree on the
// evaluation episodes, when there is a plan.
std::string gnuplot_script(const Comparison& c);

}  // namespace btforge::cli::compare
