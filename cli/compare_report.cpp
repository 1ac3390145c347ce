#include "cli/compare_report.hpp"

#include "cli/text_escape.hpp"
#include "cli/worlds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace btforge::cli::compare {
namespace {

// nlohmann writes the shortest text that reads back to the same double (CSV cells).
std::string number(double x) { return nlohmann::json(x).dump(); }

std::string fixed(double x, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

std::string formatted(const Figure& f, double x, int decimals) { return fixed(f.scale * x, decimals) + f.suffix; }
std::string formatted(const Figure& f, double x) { return formatted(f, x, f.decimals); }

nlohmann::json optional_json(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

std::string csv_cell(const std::optional<double>& x) { return x ? number(*x) : std::string(); }

// RFC 4180: a genome has commas (on(a,b)), so it is always quoted; quotes are doubled.
std::string csv_quoted(const std::string& text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

std::vector<double> values_of(const std::vector<const MethodRun*>& rows, const Figure& f) {
  std::vector<double> values;
  for (const MethodRun* r : rows)
    if (auto v = f.value(*r)) values.push_back(*v);
  return values;
}

// "2.10 [2.00–2.30]" over several runs, "6.40" for one, "–" for none; "(n of m)" when some runs
// have no value (ticks to success of runs that never succeeded).
std::string summary_cell(const std::vector<const MethodRun*>& rows, const Figure& f) {
  const std::vector<double> values = values_of(rows, f);
  if (values.empty()) return "–";
  const Spread s = spread(values);
  std::string cell = formatted(f, s.median);
  if (values.size() > 1) cell += " [" + formatted(f, s.q1) + "–" + formatted(f, s.q3) + "]";
  if (values.size() < rows.size())
    cell += " (" + std::to_string(values.size()) + " of " + std::to_string(rows.size()) + ")";
  return cell;
}

std::string row_cell(const MethodRun& r, const Figure& f) {
  const auto v = f.value(r);
  return v ? formatted(f, *v, f.row_decimals) : "–";
}

std::string disturbance_text(const Comparison& c) {
  std::string text;
  auto add = [&](const char* name, double p) {
    if (p <= 0.0) return;
    if (!text.empty()) text += ", ";
    text += std::string(name) + " " + number(p);
  };
  add("drop", c.drop_probability);
  add("knock", c.knock_probability);
  add("action failure", c.action_failure_probability);
  return text.empty() ? "no disturbances (every episode is the same)" : text;
}

bool has_plan(const Comparison& c) { return c.planner_status == "solved"; }

std::optional<double> planner_cost(const Comparison& c) {
  const auto rows = rows_of(c, "planner");
  if (rows.empty()) return std::nullopt;
  return rows.front()->cost;
}

}  // namespace

double quantile(std::vector<double> sorted_values, double p) {
  const double position = p * static_cast<double>(sorted_values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted_values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted_values[below] + fraction * (sorted_values[above] - sorted_values[below]);
}

Spread spread(std::vector<double> values) {
  Spread s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  s.median = quantile(values, 0.5);
  s.q1 = quantile(values, 0.25);
  s.q3 = quantile(values, 0.75);
  return s;
}

std::vector<const MethodRun*> rows_of(const Comparison& c, const std::string& method) {
  std::vector<const MethodRun*> rows;
  for (const auto& r : c.results)
    if (r.method == method) rows.push_back(&r);
  std::stable_sort(rows.begin(), rows.end(), [](const MethodRun* a, const MethodRun* b) { return a->run < b->run; });
  return rows;
}

const char* method_label(const std::string& method) {
  if (method == "planner") return "the planner's tree";
  if (method == "ga_seeded") return "GA seeded with the planner's tree";
  if (method == "ga_random") return "GA from random trees";
  return "unknown method";
}

const std::vector<Figure>& summary_figures() {
  static const std::vector<Figure> figures = {
      {"cost", "cost", 2, 2, 1.0, "", [](const MethodRun& r) -> std::optional<double> { return r.cost; }},
      {"success_rate", "success rate", 1, 1, 100.0, "%",
       [](const MethodRun& r) -> std::optional<double> { return r.success_rate(); }},
      {"goal_rate", "goal rate", 1, 1, 100.0, "%",
       [](const MethodRun& r) -> std::optional<double> { return r.goal_rate(); }},
      {"nodes", "nodes", 1, 0, 1.0, "",
       [](const MethodRun& r) -> std::optional<double> { return static_cast<double>(r.nodes); }},
      {"ticks_to_success", "ticks to success", 1, 1, 1.0, "", [](const MethodRun& r) { return r.ticks_to_success; }},
      {"wall_seconds", "wall ms", 1, 1, 1000.0, "",
       [](const MethodRun& r) -> std::optional<double> { return r.wall_seconds; }},
  };
  return figures;
}

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> columns = {
      "method",           "run",          "seed",     "nodes",       "cost",          "success_rate", "goal_rate",
      "ticks_to_success", "wall_seconds", "episodes", "successes",   "goals_reached", "ga_fitness",   "generations",
      "evaluations",      "ga_episodes",  "timeouts", "ga_timeouts", "genome"};
  return columns;
}

std::string comparison_csv(const Comparison& c) {
  std::string out;
  for (std::size_t i = 0; i < csv_columns().size(); ++i) out += (i ? "," : "") + csv_columns()[i];
  out += '\n';
  for (const char* method : kMethods) {
    for (const MethodRun* r : rows_of(c, method)) {
      const bool ga = r->method != "planner";
      out += r->method + "," + std::to_string(r->run) + "," + (r->seed ? std::to_string(*r->seed) : "") + "," +
             std::to_string(r->nodes) + "," + number(r->cost) + "," + number(r->success_rate()) + "," +
             number(r->goal_rate()) + "," + csv_cell(r->ticks_to_success) + "," + number(r->wall_seconds) + "," +
             std::to_string(r->episodes) + "," + std::to_string(r->successes) + "," + std::to_string(r->goals_reached) +
             "," + csv_cell(r->ga_fitness) + "," + (ga ? std::to_string(r->generations) : "") + "," +
             (ga ? std::to_string(r->evaluations) : "") + "," + (ga ? std::to_string(r->ga_episodes) : "") + "," +
             std::to_string(r->timeouts) + "," + (ga ? std::to_string(r->ga_timeouts) : "") + "," +
             csv_quoted(r->genome) + "\n";
    }
  }
  return out;
}

nlohmann::json comparison_json(const Comparison& c) {
  nlohmann::json summary = nlohmann::json::object();
  for (const char* method : kMethods) {
    const auto rows = rows_of(c, method);
    nlohmann::json m = {{"label", method_label(method)}, {"runs", rows.size()}};
    for (const Figure& f : summary_figures()) {
      const auto values = values_of(rows, f);
      if (values.empty()) {
        m[f.name] = nullptr;
        continue;
      }
      const Spread s = spread(values);
      m[f.name] = {{"count", s.count}, {"median", s.median}, {"q1", s.q1},
                   {"q3", s.q3},       {"min", s.min},       {"max", s.max}};
    }
    summary[method] = std::move(m);
  }
  nlohmann::json results = nlohmann::json::array();
  for (const char* method : kMethods) {
    for (const MethodRun* r : rows_of(c, method)) {
      const bool ga = r->method != "planner";
      nlohmann::json j = {{"method", r->method},
                          {"run", r->run},
                          {"seed", r->seed ? nlohmann::json(*r->seed) : nlohmann::json(nullptr)},
                          {"genome", r->genome},
                          {"nodes", r->nodes},
                          {"episodes", r->episodes},
                          {"successes", r->successes},
                          {"goals_reached", r->goals_reached},
                          {"cost", r->cost},
                          {"success_rate", r->success_rate()},
                          {"goal_rate", r->goal_rate()},
                          {"ticks_to_success", optional_json(r->ticks_to_success)},
                          {"wall_seconds", r->wall_seconds},
                          {"ga_fitness", optional_json(r->ga_fitness)},
                          {"generations", ga ? nlohmann::json(r->generations) : nlohmann::json(nullptr)},
                          {"evaluations", ga ? nlohmann::json(r->evaluations) : nlohmann::json(nullptr)},
                          {"ga_episodes", ga ? nlohmann::json(r->ga_episodes) : nlohmann::json(nullptr)},
                          {"timeouts", r->timeouts},
                          {"ga_timeouts", ga ? nlohmann::json(r->ga_timeouts) : nlohmann::json(nullptr)}};
      nlohmann::json history = nlohmann::json::array();
      for (const auto& g : r->history)
        history.push_back(
            {{"generation", g.generation}, {"episodes", g.episodes}, {"best", g.best}, {"median", g.median}});
      j["history"] = std::move(history);
      results.push_back(std::move(j));
    }
  }
  nlohmann::json j = {
      {"schema", kSchema},
      {"domain", c.domain},
      {"domain_file", c.domain_file},
      {"world", c.world},
      {"disturbances", disturbances_json({c.drop_probability, c.knock_probability, c.action_failure_probability})},
      {"seed", c.seed},
      {"evaluation_seed", c.evaluation_seed},
      {"runs", c.runs},
      {"episodes", c.episodes},
      {"max_ticks", c.max_ticks},
      {"policy", c.policy},
      {"ga",
       {{"policy", c.ga_policy},
        {"population", c.population},
        {"generations", c.generations},
        {"episodes_per_evaluation", c.ga_episodes_per_evaluation},
        {"selection", c.selection},
        {"config", c.ga_config}}},
      {"cost_terms", c.cost_terms},
      {"planner",
       {{"status", c.planner_status},
        {"reason", c.planner_reason},
        {"method", c.planner_method},
        {"seconds", c.planner_seconds}}},
      {"summary", std::move(summary)},
      {"results", std::move(results)},
      {"plots", c.plots}};
  if (!c.problem_file.empty()) {
    j["problem"] = c.problem;
    j["problem_file"] = c.problem_file;
  }
  return j;
}

std::string summary_table(const Comparison& c) {
  const auto& figures = summary_figures();
  std::string out = "| method | runs |";
  for (const Figure& f : figures) out += std::string(" ") + f.title + " |";
  out += "\n|---|---:|";
  for (std::size_t i = 0; i < figures.size(); ++i) out += "---:|";
  out += '\n';
  for (const char* method : kMethods) {
    const auto rows = rows_of(c, method);
    if (rows.empty()) continue;
    out += std::string("| ") + method + " | " + std::to_string(rows.size()) + " |";
    for (const Figure& f : figures) out += " " + summary_cell(rows, f) + " |";
    out += '\n';
  }
  return out;
}

std::string tick_limit_text(const Comparison& c) {
  std::uint64_t evaluation = 0, evaluated = 0, fitness = 0, fitness_episodes = 0;
  bool most = false;
  for (const MethodRun& r : c.results) {
    evaluation += r.timeouts;
    evaluated += r.episodes;
    fitness += r.ga_timeouts;
    fitness_episodes += r.ga_fitness_episodes;
    most = most || (r.episodes > 0 && 2 * r.timeouts > r.episodes) ||
           (r.ga_fitness_episodes > 0 && 2 * r.ga_timeouts > r.ga_fitness_episodes);
  }
  if (evaluation == 0 && fitness == 0) return {};
  std::string out = "At the tick limit (" + std::to_string(c.max_ticks) + "): " + std::to_string(evaluation) + " of " +
                    std::to_string(evaluated) + " evaluation episodes, " + std::to_string(fitness) + " of " +
                    std::to_string(fitness_episodes) + " fitness episodes of the GA's final trees.";
  if (most)
    out += " Most episodes of a tree ended there: its figures measure the limit, not the tree; raise --max-ticks.";
  return out;
}

std::string report_markdown(const Comparison& c) {
  const auto& figures = summary_figures();
  std::string out = "# btforge compare: " + markdown_text(c.task()) + "\n\n";
  out += markdown_text(c.domain_file) + (c.problem_file.empty() ? "" : " " + markdown_text(c.problem_file)) +
         " in the " + markdown_text(c.world) + " world, " + disturbance_text(c) + "; seed " + std::to_string(c.seed) +
         ". Every tree was evaluated on the same " + std::to_string(c.episodes) + " episodes, " + c.policy +
         " (the GA's fitness episodes: " + c.ga_policy + ").\n\n";
  if (const std::string t = tick_limit_text(c); !t.empty()) out += "**" + t + "**\n\n";
  if (!has_plan(c))
    out += "**The planner found no plan** (" + markdown_text(c.planner_status) +
           "): " + markdown_text(c.planner_reason) + ". Only the GA from random trees was run.\n\n";

  out +=
      "## Summary\n\nMedian over the runs of each method, with the inter-quartile range [q1–q3] "
      "(the planner is deterministic and runs once).\n\n" +
      summary_table(c);

  for (const char* method : kMethods) {
    const auto rows = rows_of(c, method);
    if (rows.empty()) continue;
    const bool ga = std::string(method) != "planner";
    out += std::string("\n## ") + method + ": " + method_label(method) +
           (ga || c.planner_method.empty() ? "" : " (" + markdown_text(c.planner_method) + ")") + "\n\n| run | seed |";
    for (const Figure& f : figures) out += std::string(" ") + f.title + " |";
    if (ga) out += " GA's fitness | generations | evaluations | GA episodes |";
    out += "\n|---:|---:|";
    for (std::size_t i = 0; i < figures.size() + (ga ? 4 : 0); ++i) out += "---:|";
    out += '\n';
    for (const MethodRun* r : rows) {
      out += "| " + std::to_string(r->run) + " | " + (r->seed ? std::to_string(*r->seed) : "–") + " |";
      for (const Figure& f : figures) out += " " + row_cell(*r, f) + " |";
      if (ga)
        out += " " + (r->ga_fitness ? fixed(*r->ga_fitness, 2) : "–") + " | " + std::to_string(r->generations) + " | " +
               std::to_string(r->evaluations) + " | " + std::to_string(r->ga_episodes) + " |";
      out += '\n';
    }
  }

  if (!c.plots.empty()) {
    out += "\n## Cost against episodes\n\n![cost against cumulative episodes](" + std::string(kPlotBase) +
           ".png)\n\nEach GA variant's line is the median over its " + std::to_string(c.runs) +
           " runs of the best fitness in the population (the GA's figure: the cost plus its own terms, see Columns), "
           "as the GA estimated it from its own episodes, against the "
           "episodes the run had spent, its episodes " +
           c.ga_policy +
           "; the band is the inter-quartile range. The point with error bars at the "
           "end is the same runs' final trees' cost on the evaluation episodes, " +
           c.policy + " (median and IQR)";
    if (c.policy == c.ga_policy)
      out +=
          ": both under one policy, so in a disturbed world the GA's estimate of its best tree is optimistic (it kept "
          "the tree that was lucky), the point is not. ";
    else
      out += ". **The line and the points are under different policies** (the line " + c.ga_policy + ", the points " +
             c.policy +
             "), and the line is the fitness, not the cost: an episode that ends at the tree's first Failure pays "
             "for it where a retried one goes on to the goal, so the line may lie far above the points (or below "
             "them) and is no estimate of them; compare the points with the planner's line. ";
    if (const auto p = planner_cost(c))
      out += "The dashed line is the planner's tree's cost on the evaluation episodes, " + c.policy + " (" +
             fixed(*p, 2) + "). ";
    out += "Redraw with `gnuplot " + std::string(kScriptFile) + "` in this directory.\n";
  }

  out += "\n## What was run\n\n";
  if (has_plan(c))
    out += "- **planner**: once (it is deterministic), its tree made by " +
           (c.planner_method.empty() ? std::string("PA-BT") : "`" + markdown_text(c.planner_method) + "`") +
           " (the `method` of `btforge plan --json`), " + fixed(1000.0 * c.planner_seconds, 1) + " ms.\n";
  else
    out +=
        "- **planner**: no plan (" + markdown_text(c.planner_status) + "): " + markdown_text(c.planner_reason) + ".\n";
  out += "- **ga_seeded** and **ga_random**: " + std::to_string(c.runs) + " runs each of the GA, population " +
         std::to_string(c.population) + ", " + std::to_string(c.generations) + " generations, " +
         std::to_string(c.ga_episodes_per_evaluation) + " episode(s) per evaluation, " + c.selection +
         " selection; the initial population is the planner's tree and its mutants (ga_seeded) or random trees "
         "(ga_random). Run r of both variants has the same seed, sim::mix_seed(sim::mix_seed(" +
         std::to_string(c.seed) + ", stable_hash(\"ga\")), r). The final tree of a run is the best it found.\n";
  out += "- **Evaluation**: every final tree and the planner's ran the same " + std::to_string(c.episodes) +
         " episodes, episode i seeded with sim::episode_seed(" + std::to_string(c.evaluation_seed) +
         ", i) (seeds the GA never used), at most " + std::to_string(c.max_ticks) +
         " ticks each (--max-ticks; the GA's fitness episodes too).\n";
  out += "- **Columns**: *cost* is the mean over the evaluation episodes of the episode's cost, here " +
         markdown_text(c.cost_terms.empty() ? std::string("0") : c.cost_terms) +
         " (the executed actions' costs when the domain has them, then the weights of its cost: section, as "
         "`btforge run` prints them); *success rate* the share of episodes in which the tree returned "
         "Success; *goal rate* the share that ended with every goal literal holding; *ticks to success* the "
         "mean ticks (0.1 s each) of "
         "the successful episodes; *wall ms* the planning time or the GA run's time (evaluation not included). "
         "*GA's fitness* is what the GA ranked its final tree by, from its own episodes: the episode's cost plus "
         "the GA's terms (the goal agenda's distance below the goal, one unmet goal literal's cost for a goal "
         "reached without the root's Success), so it is not the *cost* column's figure.\n";
  out +=
      "- **Files**: comparison.csv (one row per method and run), comparison.json (schema " + std::string(kSchema) + ")";
  if (!c.plots.empty()) {
    out += ", ";
    for (std::size_t i = 0; i < c.plots.size(); ++i) out += (i ? ", " : "") + c.plots[i];
    out += ", " + std::string(kScriptFile) + " and its data files";
  }
  out += ".\n";
  return out;
}

std::string curve_file(const std::string& method) { return "curve_" + method + ".dat"; }

std::vector<CurvePoint> cost_curve(const Comparison& c, const std::string& method) {
  const auto rows = rows_of(c, method);
  std::vector<const MethodRun*> runs;
  for (const MethodRun* r : rows)
    if (!r->history.empty()) runs.push_back(r);
  if (runs.empty()) return {};
  std::set<std::uint64_t> breakpoints;
  std::uint64_t start = 0;  // every run has finished generation 0 from here on
  for (const MethodRun* r : runs) {
    for (const auto& g : r->history) breakpoints.insert(g.episodes);
    start = std::max(start, r->history.front().episodes);
  }
  std::vector<CurvePoint> curve;
  for (std::uint64_t x : breakpoints) {
    if (x < start) continue;
    std::vector<double> values;
    for (const MethodRun* r : runs) {
      // The last generation that had finished when the run had spent x episodes.
      double value = r->history.front().best;
      for (const auto& g : r->history) {
        if (g.episodes > x) break;
        value = g.best;
      }
      values.push_back(value);
    }
    const Spread s = spread(values);
    curve.push_back({static_cast<double>(x), s.median, s.q1, s.q3, s.min, s.max});
  }
  return curve;
}

std::string curve_data(const std::vector<CurvePoint>& curve, const std::string& method) {
  std::string out = "# " + method +
                    ": best cost in the population against cumulative episodes, over runs\n"
                    "# episodes median q1 q3 min max\n";
  auto line = [&](double x, const CurvePoint& p) {
    out += number(x) + " " + number(p.median) + " " + number(p.q1) + " " + number(p.q3) + " " + number(p.min) + " " +
           number(p.max) + "\n";
  };
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (i > 0) line(curve[i].episodes, curve[i - 1]);  // the step: old value up to the breakpoint
    line(curve[i].episodes, curve[i]);
  }
  return out;
}

std::string gnuplot_script(const Comparison& c) {
  struct Style {
    const char* method;
    const char* colour;
  };
  const Style styles[] = {{"ga_seeded", "#1f77b4"}, {"ga_random", "#ff7f0e"}};
  double low = std::numeric_limits<double>::infinity(), high = 0.0, right = 0.0;
  std::vector<std::string> plots;
  std::string blocks;  // gnuplot data blocks of the final points
  for (const Style& s : styles) {
    const auto curve = cost_curve(c, s.method);
    if (curve.empty()) continue;
    for (const auto& p : curve) {
      low = std::min(low, p.q1);
      high = std::max(high, p.q3);
      right = std::max(right, p.episodes);
    }
    const std::string file = gnuplot_string(curve_file(s.method));
    plots.push_back(file + " using 1:3:4 with filledcurves lc rgb '" + s.colour + "' notitle");
    plots.push_back(file + " using 1:2 with lines lw 2 lc rgb '" + s.colour + "' title " +
                    gnuplot_string(std::string(s.method) + ": " + method_label(s.method) + ", GA's fitness " +
                                   c.ga_policy + " (median, IQR)"));
    // The final trees on the evaluation episodes, where the GA's budget ended.
    std::vector<double> costs, budgets;
    for (const MethodRun* r : rows_of(c, s.method)) {
      costs.push_back(r->cost);
      budgets.push_back(static_cast<double>(r->ga_episodes));
    }
    const Spread final_cost = spread(costs);
    low = std::min(low, final_cost.q1);
    high = std::max(high, final_cost.q3);
    blocks += "$final_" + std::string(s.method) + " << EOD\n" + number(spread(budgets).median) + " " +
              number(final_cost.median) + " " + number(final_cost.q1) + " " + number(final_cost.q3) + "\nEOD\n";
    plots.push_back(
        "$final_" + std::string(s.method) + " using 1:2:3:4 with yerrorbars pt 7 ps 1.5 lw 2 lc rgb '" + s.colour +
        "' title " +
        gnuplot_string(std::string(s.method) + ": final trees' cost on the evaluation episodes, " + c.policy));
  }
  const auto planner = planner_cost(c);
  if (planner) {
    low = std::min(low, *planner);
    high = std::max(high, *planner);
    plots.push_back("planner_cost with lines dt 2 lw 2 lc rgb '#d62728' title sprintf(" +
                    gnuplot_string("planner's tree's cost on the evaluation episodes, " + c.policy + " (%.2f)") +
                    ", planner_cost)");
  }
  // Seeded runs sit near the planner's cost, unseeded ones hundreds above it: a log axis shows both.
  const bool log_y = low > 0.0 && high / low > 20.0;

  std::string out = "# btforge compare: " + gnuplot_string(c.task()) +
                    ", cost against cumulative episodes.\n"
                    "# Redraw (or restyle, then redraw) in this directory: gnuplot " +
                    std::string(kScriptFile) +
                    "\n"
                    "if (!exists(\"png_file\")) png_file = '" +
                    std::string(kPlotBase) +
                    ".png'\n"
                    "if (!exists(\"svg_file\")) svg_file = '" +
                    std::string(kPlotBase) + ".svg'\n";
  if (planner) out += "planner_cost = " + number(*planner) + "\n";
  out += blocks;
  out += "set title " +
         gnuplot_string(c.task() + ", " + c.world + " world, " + disturbance_text(c) + ": median over " +
                        std::to_string(c.runs) + " runs; lines: GA's fitness " + c.ga_policy +
                        ", points and dashes: cost " + c.policy) +
         "\n"
         "set xlabel 'episodes run by the GA (cumulative)'\n"
         "set ylabel 'cost (lower is better)'\n";
  if (log_y) out += "set logscale y\n";
  // A little room right of the last generation for the final trees' error bars.
  if (right > 0.0) out += "set xrange [0:" + number(std::ceil(right * 1.04)) + "]\n";
  // gnuplot's automatic margin leaves the key box below the plot over the x label (the s11
  // trial's hangar plot): the margin is the key's lines, the label's and the tics', in
  // character heights.
  const auto entries = std::count_if(plots.begin(), plots.end(),
                                     [](const std::string& p) { return p.find(" title ") != std::string::npos; });
  out += "set bmargin " + std::to_string(entries + 6) + "\n";
  out +=
      "set grid\n"
      "set key below box height 1.5\n"
      "set style fill transparent solid 0.25 noborder\n";
  std::string plot = "plot ";
  if (plots.empty()) {
    plot += "NaN notitle";
  } else {
    for (std::size_t i = 0; i < plots.size(); ++i) plot += (i ? ", \\\n     " : "") + plots[i];
  }
  plot += "\n";
  out += "\nset terminal pngcairo size 960,640 noenhanced font 'sans,10'\nset output png_file\n" + plot +
         "set output\n"
         "\nset terminal svg size 960,640 dynamic noenhanced font 'sans,10' background rgb 'white'\nset output "
         "svg_file\n" +
         plot + "set output\n";
  return out;
}

}  // namespace btforge::cli::compare
