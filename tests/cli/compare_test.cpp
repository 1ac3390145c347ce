// btforge compare: the pure report builders (cli/compare_report.cpp, compiled in) on hand-made
// data, then the command end to end: the report agrees with the CSV, the plots are real PNG and
// SVG, the JSON has its documented fields, and bad input, no plan and a missing gnuplot give
// the documented exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "cli/compare_report.hpp"
#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::read_all;
using testing::run_cli;
namespace compare = cli::compare;

// ---- CSV and markdown readers of our own, so the test does not trust the code it checks ----

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        cells.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      cells.emplace_back();
    } else {
      cells.back() += ch;
    }
  }
  return cells;
}

using CsvRow = std::map<std::string, std::string>;

std::vector<CsvRow> parse_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto header = split_csv_line(line);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    const auto cells = split_csv_line(line);
    EXPECT_EQ(cells.size(), header.size()) << line;
    CsvRow row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

// The cells of the markdown table rows under `heading` (up to the next heading), header row first.
std::vector<std::vector<std::string>> markdown_table(const std::string& report, const std::string& heading) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(report);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      if (inside) break;
      inside = line.rfind(heading, 0) == 0;
      continue;
    }
    if (!inside || line.empty() || line[0] != '|' || line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|') {
        const auto first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
        cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

std::string fmt(double x, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

// Type-7 quantile, written out again here.
double q7(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

struct Column {
  const char* csv;
  int decimals, row_decimals;
  double scale;
  const char* suffix;
};
// The report's figure columns after "method | runs" (summary) or "run | seed" (per-run tables).
const Column kColumns[] = {
    {"cost", 2, 2, 1.0, ""},  {"success_rate", 1, 1, 100.0, "%"},  {"goal_rate", 1, 1, 100.0, "%"},
    {"nodes", 1, 0, 1.0, ""}, {"ticks_to_success", 1, 1, 1.0, ""}, {"wall_seconds", 1, 1, 1000.0, ""}};

// What the summary cell of a column must read, from the CSV's values.
std::string expected_summary_cell(const std::vector<CsvRow>& rows, const Column& col) {
  std::vector<double> values;
  for (const auto& r : rows)
    if (!r.at(col.csv).empty()) values.push_back(std::stod(r.at(col.csv)) * col.scale);
  if (values.empty()) return "–";
  const int decimals = col.decimals;
  const std::string suffix = col.suffix;
  std::string cell = fmt(q7(values, 0.5), decimals) + suffix;
  if (values.size() > 1)
    cell += " [" + fmt(q7(values, 0.25), decimals) + suffix + "–" + fmt(q7(values, 0.75), decimals) + suffix + "]";
  if (values.size() < rows.size())
    cell += " (" + std::to_string(values.size()) + " of " + std::to_string(rows.size()) + ")";
  return cell;
}

// ---- the pure functions ----

TEST(CompareReport, QuartilesInterpolateBetweenOrderStatistics) {
  const auto s = compare::spread({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  const auto one = compare::spread({7.0});
  EXPECT_DOUBLE_EQ(one.q1, 7.0);
  EXPECT_DOUBLE_EQ(one.q3, 7.0);
  EXPECT_EQ(compare::spread({}).count, 0u);
}

compare::MethodRun ga_run(const char* method, int run, double cost, std::vector<compare::GenerationPoint> history) {
  compare::MethodRun r;
  r.method = method;
  r.run = run;
  r.seed = 100 + run;
  r.genome = "s( on(a,b) place(a,b) )";
  r.nodes = 3;
  r.episodes = 4;
  r.successes = static_cast<std::size_t>(2 * run);
  r.goals_reached = 2;
  r.cost = cost;
  if (r.successes) r.ticks_to_success = 10.0 + run;
  r.wall_seconds = 0.5;
  r.ga_fitness = cost - 1.0;
  r.generations = static_cast<int>(history.size());
  r.evaluations = 40;
  r.ga_episodes = history.empty() ? 0 : history.back().episodes;
  r.history = std::move(history);
  return r;
}

compare::Comparison sample_comparison() {
  compare::Comparison c;
  c.domain = "toy";
  c.domain_file = "toy.yaml";
  c.world = "symbolic";
  c.action_failure_probability = 0.1;
  c.runs = 2;
  c.episodes = 4;
  c.population = 4;
  c.generations = 3;
  c.ga_episodes_per_evaluation = 1;
  c.selection = "tournament";
  c.planner_status = "solved";
  compare::MethodRun planner;
  planner.method = "planner";
  planner.genome = "s( on(a,b) )";
  planner.nodes = 2;
  planner.episodes = 4;
  planner.successes = 4;
  planner.goals_reached = 4;
  planner.cost = 6.4;
  planner.ticks_to_success = 9.0;
  planner.wall_seconds = 0.01;
  c.results.push_back(planner);
  c.results.push_back(ga_run("ga_seeded", 0, 3.0, {{0, 10, 6.0, 7.0}, {1, 20, 4.0, 6.0}, {2, 30, 2.0, 5.0}}));
  c.results.push_back(ga_run("ga_seeded", 1, 5.0, {{0, 12, 6.4, 7.0}, {1, 25, 5.0, 6.0}}));
  c.results.push_back(ga_run("ga_random", 0, 400.0, {{0, 10, 500.0, 500.0}, {1, 20, 400.0, 500.0}}));
  c.results.push_back(ga_run("ga_random", 1, 500.0, {{0, 10, 500.0, 500.0}, {1, 20, 500.0, 500.0}}));
  return c;
}

// The "optimistic" reading of the curve holds only when the curve and the points share a policy.
TEST(CompareReport, TheOptimisticSentenceNeedsOnePolicy) {
  compare::Comparison c = sample_comparison();
  c.plots = {"cost_vs_episodes.png"};
  c.policy = "until goal";
  c.ga_policy = "until status";
  const std::string differ = compare::report_markdown(c);
  EXPECT_EQ(differ.find("optimistic"), std::string::npos) << differ;
  EXPECT_NE(differ.find("under different policies"), std::string::npos) << differ;
  EXPECT_NE(compare::gnuplot_script(c).find("fitness until status (median"), std::string::npos);
  c.policy = "until status";
  const std::string same = compare::report_markdown(c);
  EXPECT_NE(same.find("optimistic"), std::string::npos) << same;
  EXPECT_EQ(same.find("under different policies"), std::string::npos) << same;
}

TEST(CompareReport, CostCurveIsTheMedianOfStepFunctions) {
  const auto curve = compare::cost_curve(sample_comparison(), "ga_seeded");
  // Breakpoints 10, 12, 20, 25, 30; the curve starts once both runs have a generation 0 (12).
  ASSERT_EQ(curve.size(), 4u);
  EXPECT_EQ(curve[0].episodes, 12.0);
  EXPECT_DOUBLE_EQ(curve[0].median, (6.0 + 6.4) / 2);
  EXPECT_EQ(curve[1].episodes, 20.0);
  EXPECT_DOUBLE_EQ(curve[1].median, (4.0 + 6.4) / 2);
  EXPECT_EQ(curve[2].episodes, 25.0);
  EXPECT_DOUBLE_EQ(curve[2].min, 4.0);
  EXPECT_DOUBLE_EQ(curve[2].max, 5.0);
  // Run 1 ended at 25 episodes and holds its last value.
  EXPECT_EQ(curve[3].episodes, 30.0);
  EXPECT_DOUBLE_EQ(curve[3].median, (2.0 + 5.0) / 2);
  EXPECT_TRUE(compare::cost_curve(sample_comparison(), "nothing").empty());
  // Steps: every breakpoint after the first is written twice (old value, then new).
  const std::string data = compare::curve_data(curve, "ga_seeded");
  std::istringstream in(data);
  std::string line;
  int points = 0;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') ++points;
  EXPECT_EQ(points, 7);
}

TEST(CompareReport, SummaryCellsAreMediansWithTheInterQuartileRange) {
  const compare::Comparison c = sample_comparison();
  const auto table = markdown_table(compare::report_markdown(c), "## Summary");
  ASSERT_EQ(table.size(), 4u);  // header + three methods
  EXPECT_EQ(table[1][0], "planner");
  EXPECT_EQ(table[1][2], "6.40");
  EXPECT_EQ(table[2][0], "ga_seeded");
  EXPECT_EQ(table[2][1], "2");
  EXPECT_EQ(table[2][2], "4.00 [3.50–4.50]");
  EXPECT_EQ(table[2][3], "25.0% [12.5%–37.5%]");  // successes 0 and 2 of 4
  EXPECT_EQ(table[2][6], "11.0 (1 of 2)");        // only run 1 succeeded, after 11 ticks
  const auto planner_table = markdown_table(compare::report_markdown(c), "## planner");
  ASSERT_EQ(planner_table.size(), 2u);
}

// The legend says what the cost adds up (action costs too) and which method made the planner's
// tree, not always "PA-BT".
TEST(CompareReport, TheReportNamesTheCostTermsAndThePlannersMethod) {
  compare::Comparison c = sample_comparison();
  c.planner_method = "search-gbfs-ff-costs";
  c.cost_terms = "action costs + 0.1 per node + 100 per unmet goal literal";
  const std::string report = compare::report_markdown(c);
  EXPECT_NE(report.find("## planner: the planner's tree (search-gbfs-ff-costs)"), std::string::npos) << report;
  EXPECT_NE(report.find("made by `search-gbfs-ff-costs`"), std::string::npos) << report;
  EXPECT_EQ(report.find("PA-BT"), std::string::npos) << report;
  EXPECT_NE(report.find("episode's cost, here action costs + 0.1 per node + 100 per unmet goal literal"),
            std::string::npos)
      << report;
  const nlohmann::json j = compare::comparison_json(c);
  EXPECT_EQ(j["planner"]["method"], "search-gbfs-ff-costs");
  EXPECT_EQ(j["cost_terms"], c.cost_terms);
}

// A PDDL task is named as every JSON output names it: the domain's name in `domain`, the problem
// beside it; the report's title and legend name both.
TEST(CompareReport, APddlTaskIsNamedAsEveryCommandNamesIt) {
  compare::Comparison c = sample_comparison();
  c.domain = "blocksworld";
  c.domain_file = "bw-domain.pddl";
  c.problem = "p1";
  c.problem_file = "bw-p1.pddl";
  const nlohmann::json j = compare::comparison_json(c);
  EXPECT_EQ(j["domain"], "blocksworld");
  EXPECT_EQ(j["problem"], "p1");
  EXPECT_EQ(j["domain_file"], "bw-domain.pddl");
  EXPECT_EQ(j["problem_file"], "bw-p1.pddl");
  const std::string report = compare::report_markdown(c);
  EXPECT_EQ(report.rfind("# btforge compare: blocksworld/p1\n", 0), 0u) << report;
  EXPECT_NE(report.find("bw-domain.pddl bw-p1.pddl in the symbolic world"), std::string::npos) << report;
  // A YAML task has no problem fields.
  EXPECT_FALSE(compare::comparison_json(sample_comparison()).contains("problem_file"));
}

TEST(CompareReport, CsvQuotesGenomesAndHasOneRowPerMethodAndRun) {
  const auto rows = parse_csv(compare::comparison_csv(sample_comparison()));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].at("method"), "planner");
  EXPECT_EQ(rows[0].at("seed"), "");
  EXPECT_EQ(rows[0].at("genome"), "s( on(a,b) )");
  EXPECT_EQ(rows[0].at("ga_fitness"), "");
  EXPECT_EQ(rows[1].at("seed"), "100");
  EXPECT_EQ(std::stod(rows[4].at("cost")), 500.0);
  EXPECT_EQ(rows[1].at("ticks_to_success"), "");  // run 0 never succeeded
}

TEST(CompareReport, GnuplotScriptDrawsBothVariantsThePlannerAndBothTerminals) {
  compare::Comparison c = sample_comparison();
  std::string script = compare::gnuplot_script(c);
  for (const char* piece : {"curve_ga_seeded.dat", "curve_ga_random.dat", "planner_cost = 6.4", "set terminal pngcairo",
                            "set terminal svg", "set logscale y", "filledcurves"})
    EXPECT_NE(script.find(piece), std::string::npos) << piece << "\n" << script;
  c.results.erase(c.results.begin());  // no planner row: no line
  c.planner_status = "unreachable";
  script = compare::gnuplot_script(c);
  EXPECT_EQ(script.find("planner_cost"), std::string::npos);
}

// The key box below the plot covered half the x label: the bottom margin holds the key's lines
// (one per titled plot) and the label, and the label is not moved up into the key.
TEST(CompareReport, TheKeyBelowThePlotLeavesRoomForTheXLabel) {
  const compare::Comparison c = sample_comparison();
  const std::string script = compare::gnuplot_script(c);
  std::size_t titled = 0;
  for (std::size_t at = script.find(" title "); at != std::string::npos; at = script.find(" title ", at + 1)) ++titled;
  titled /= 2;  // the plot command is written twice, for the PNG and the SVG
  ASSERT_GT(titled, 0u) << script;
  const std::size_t margin = script.find("set bmargin ");
  ASSERT_NE(margin, std::string::npos) << script;
  EXPECT_GE(std::stoul(script.substr(margin + 12)), titled + 5) << script;
  EXPECT_EQ(script.find("set xlabel 'episodes run by the GA (cumulative)' offset"), std::string::npos) << script;
}

// A name that reached the script raw ran `!touch PWNED` through gnuplot, and ESC bytes reached
// report.md. The readers refuse such names; the writers escape whatever they are given anyway.
TEST(CompareReport, HostileTextStaysInertInTheScriptAndTheReport) {
  compare::Comparison c = sample_comparison();
  c.domain = "gp\n!touch PWNED\n#'`id`\x1b[2J</script>";
  c.domain_file = "a`b\n# heading <img src=x>.yaml";
  c.planner_status = "gave_up";
  c.planner_reason = "[link](http://x) \x1b]0;title\x07";
  const std::string script = compare::gnuplot_script(c);
  std::istringstream lines(script);
  std::string line;
  while (std::getline(lines, line)) {
    EXPECT_NE(line.rfind("!", 0), 0u) << line;  // a shell command
    if (line.find("PWNED") != std::string::npos) {
      EXPECT_NE(line.find("'gp\\x0a!touch PWNED"), std::string::npos) << line;  // inside a string
    }
    EXPECT_EQ(line.find('\x1b'), std::string::npos) << line;
  }
  EXPECT_NE(script.find("'gp\\x0a!touch PWNED\\x0a#''`id`\\x1b[2J</script>"), std::string::npos) << script;
  const std::string report = compare::report_markdown(c);
  for (const char* bad : {"\x1b", "\x07", "<img", "</script", "\n# heading", "[link]("})
    EXPECT_EQ(report.find(bad), std::string::npos) << bad << "\n" << report;
  EXPECT_NE(report.find("# btforge compare: gp\\\\x0a!touch PWNED"), std::string::npos) << report;
  EXPECT_NE(report.find("a\\`b"), std::string::npos) << report;  // no code span opens
  EXPECT_NE(report.find("&lt;img src=x&gt;"), std::string::npos) << report;
}

// ---- the command ----

struct CompareRun {
  std::string dir;
  testing::CliResult result;
};

const CompareRun& tower_run() {
  static const CompareRun run = [] {
    CompareRun r;
    r.dir = ::testing::TempDir() + "compare_tower3_" + std::to_string(::getpid());
    std::filesystem::remove_all(r.dir);  // a run of another process with this pid may have left it
    r.result = run_cli(
        "compare domains/tower3.yaml --runs 3 --generations 40 --episodes 30 --seed 7 --threads 2 --json --out " +
        r.dir);
    return r;
  }();
  return run;
}

TEST(CliCompare, WritesEveryFileAndExitsZero) {
  const auto& run = tower_run();
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  for (const char* file : {"report.md", "comparison.csv", "comparison.json", "cost_vs_episodes.png",
                           "cost_vs_episodes.svg", "cost_vs_episodes.gp", "curve_ga_seeded.dat", "curve_ga_random.dat"})
    EXPECT_TRUE(std::filesystem::is_regular_file(run.dir + "/" + file)) << file;
  for (const auto& entry : std::filesystem::directory_iterator(run.dir))
    EXPECT_NE(entry.path().extension(), ".tmp") << "temporary file left behind: " << entry.path();
}

// C7: the evaluation's policy (default until goal) and the GA's fitness policy are named in the
// JSON and in the report beside the figures.
TEST(CliCompare, ThePolicyIsNamedInTheJsonAndTheReport) {
  const auto& run = tower_run();
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  const auto j = nlohmann::json::parse(run.result.out);
  EXPECT_EQ(j["policy"], "until goal");
  EXPECT_EQ(j["ga"]["policy"], "until status");
  EXPECT_NE(read_all(run.dir + "/report.md").find("episodes, until goal (the GA's fitness episodes: until status)"),
            std::string::npos);
}

TEST(CliCompare, TakesUntilAndReplan) {
  const std::string dir = ::testing::TempDir() + "compare_policy_" + std::to_string(::getpid());
  const auto r = run_cli(
      "compare domains/tower3.yaml --runs 1 --generations 2 --population 4 --episodes 5 --seed 3 "
      "--threads 1 --until status --replan --json --out " +
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["policy"], "until status, replanning");
}

TEST(CliCompare, ReportNumbersMatchTheCsv) {
  const auto& run = tower_run();
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  const auto rows = parse_csv(read_all(run.dir + "/comparison.csv"));
  const std::string report = read_all(run.dir + "/report.md");
  std::map<std::string, std::vector<CsvRow>> by_method;
  for (const auto& r : rows) by_method[r.at("method")].push_back(r);
  ASSERT_EQ(by_method["planner"].size(), 1u);
  ASSERT_EQ(by_method["ga_seeded"].size(), 3u);
  ASSERT_EQ(by_method["ga_random"].size(), 3u);

  const auto summary = markdown_table(report, "## Summary");
  ASSERT_EQ(summary.size(), 4u) << report;
  for (std::size_t i = 1; i < summary.size(); ++i) {
    const auto& cells = summary[i];
    const auto& method_rows = by_method.at(cells.at(0));
    EXPECT_EQ(cells.at(1), std::to_string(method_rows.size()));
    for (std::size_t k = 0; k < std::size(kColumns); ++k)
      EXPECT_EQ(cells.at(2 + k), expected_summary_cell(method_rows, kColumns[k]))
          << cells.at(0) << " " << kColumns[k].csv;
  }
  // Every per-run row of each method's table is the CSV's row.
  for (const auto& [method, method_rows] : by_method) {
    const auto table = markdown_table(report, "## " + method + ":");
    ASSERT_EQ(table.size(), method_rows.size() + 1) << method;
    for (std::size_t i = 0; i < method_rows.size(); ++i) {
      const auto& cells = table[i + 1];
      EXPECT_EQ(cells.at(0), method_rows[i].at("run"));
      EXPECT_EQ(cells.at(1), method_rows[i].at("seed").empty() ? "–" : method_rows[i].at("seed"));
      for (std::size_t k = 0; k < std::size(kColumns); ++k) {
        const std::string& v = method_rows[i].at(kColumns[k].csv);
        const std::string expected =
            v.empty() ? "–" : fmt(std::stod(v) * kColumns[k].scale, kColumns[k].row_decimals) + kColumns[k].suffix;
        EXPECT_EQ(cells.at(2 + k), expected) << method << " run " << i << " " << kColumns[k].csv;
      }
    }
  }
  // The CSV's rates are its counts over the episodes.
  for (const auto& r : rows) {
    EXPECT_EQ(r.at("episodes"), "30");
    EXPECT_DOUBLE_EQ(std::stod(r.at("success_rate")), std::stod(r.at("successes")) / 30.0);
    EXPECT_DOUBLE_EQ(std::stod(r.at("goal_rate")), std::stod(r.at("goals_reached")) / 30.0);
  }
}

TEST(CliCompare, PlotsAreValidPngAndSvg) {
  const auto& run = tower_run();
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  const std::string png = read_all(run.dir + "/cost_vs_episodes.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  tinyxml2::XMLDocument svg;
  ASSERT_EQ(svg.LoadFile((run.dir + "/cost_vs_episodes.svg").c_str()), tinyxml2::XML_SUCCESS) << svg.ErrorStr();
  ASSERT_NE(svg.RootElement(), nullptr);
  EXPECT_STREQ(svg.RootElement()->Name(), "svg");
  // The legend names both GA variants and the planner's line.
  const std::string svg_text = read_all(run.dir + "/cost_vs_episodes.svg");
  // Each series names its policy: the curves are the GA's fitness until status, the points and the
  // planner's line the cost until goal.
  for (const char* label :
       {"ga_seeded", "ga_random", "fitness until status (median", "evaluation episodes, until goal ("})
    EXPECT_NE(svg_text.find(label), std::string::npos) << label;
  // The data files hold the curve the JSON's histories give.
  EXPECT_NE(read_all(run.dir + "/curve_ga_seeded.dat").find("# episodes median q1 q3 min max"), std::string::npos);
}

TEST(CliCompare, JsonHasTheDocumentedFields) {
  const auto& run = tower_run();
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  const auto j = nlohmann::json::parse(read_all(run.dir + "/comparison.json"));
  EXPECT_EQ(nlohmann::json::parse(run.result.out), j);  // --json prints the same document
  EXPECT_EQ(j["schema"], "btforge.compare/3");
  for (const char* key : {"domain", "domain_file", "world", "disturbances", "seed", "evaluation_seed", "runs",
                          "episodes", "max_ticks", "ga", "planner", "summary", "results", "plots"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["domain"], "tower3");
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["episodes"], 30);
  EXPECT_EQ(j["ga"]["generations"], 40);
  EXPECT_DOUBLE_EQ(j["disturbances"]["action_failure_probability"].get<double>(), 0.1);  // compare's default
  EXPECT_EQ(j["planner"]["status"], "solved");
  for (const char* method : {"planner", "ga_seeded", "ga_random"}) {
    ASSERT_TRUE(j["summary"].contains(method)) << method;
    for (const char* figure : {"cost", "success_rate", "goal_rate", "nodes", "ticks_to_success", "wall_seconds"})
      ASSERT_TRUE(j["summary"][method].contains(figure)) << method << " " << figure;
    for (const char* stat : {"count", "median", "q1", "q3", "min", "max"})
      EXPECT_TRUE(j["summary"][method]["cost"].contains(stat)) << stat;
  }
  ASSERT_EQ(j["results"].size(), 7u);
  std::set<std::uint64_t> seeds;
  for (const auto& r : j["results"]) {
    for (const char* key : {"method", "run", "seed", "genome", "nodes", "episodes", "successes", "goals_reached",
                            "cost", "success_rate", "goal_rate", "ticks_to_success", "wall_seconds", "ga_fitness",
                            "generations", "evaluations", "ga_episodes", "history"})
      EXPECT_TRUE(r.contains(key)) << key;
    if (r["method"] == "planner") {
      EXPECT_TRUE(r["seed"].is_null());
      EXPECT_TRUE(r["history"].empty());
    } else {
      EXPECT_EQ(r["history"].size(), 40u);
      EXPECT_EQ(r["history"].back()["episodes"], r["ga_episodes"]);
      if (r["method"] == "ga_seeded") seeds.insert(r["seed"].get<std::uint64_t>());
    }
  }
  EXPECT_EQ(seeds.size(), 3u);  // three different runs
  // Paired: run r of both variants shares its seed.
  for (const auto& a : j["results"])
    for (const auto& b : j["results"])
      if (a["method"] == "ga_seeded" && b["method"] == "ga_random" && a["run"] == b["run"]) {
        EXPECT_EQ(a["seed"], b["seed"]);
      }
  EXPECT_EQ(j["plots"], nlohmann::json({"cost_vs_episodes.png", "cost_vs_episodes.svg"}));
}

TEST(CliCompare, SameSeedOtherThreadCountGivesTheSameFigures) {
  const auto& run = tower_run();
  ASSERT_EQ(run.result.exit_code, 0) << run.result.err;
  const std::string dir = run.dir + "_one_thread";
  const auto again =
      run_cli("compare domains/tower3.yaml --runs 3 --generations 40 --episodes 30 --seed 7 --threads 1 --out " + dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("| ga_seeded | 3 |"), std::string::npos) << again.out;
  const auto a = parse_csv(read_all(run.dir + "/comparison.csv")), b = parse_csv(read_all(dir + "/comparison.csv"));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const char* column : {"method", "seed", "nodes", "cost", "successes", "goals_reached", "ga_fitness", "genome"})
      EXPECT_EQ(a[i].at(column), b[i].at(column)) << i << " " << column;
}

TEST(CliCompare, BadInputExitsTwo) {
  const std::string dir = ::testing::TempDir() + "compare_bad_" + std::to_string(::getpid());
  EXPECT_EQ(run_cli("compare domains/tower3.yaml").exit_code, 2);  // --out is required
  EXPECT_EQ(run_cli("compare domains/no_such_domain.yaml --out " + dir).exit_code, 2);
  EXPECT_EQ(run_cli("compare domains/tower3.yaml --runs 0 --out " + dir).exit_code, 2);
  EXPECT_EQ(run_cli("compare domains/tower3.yaml --episodes 0 --out " + dir).exit_code, 2);
  EXPECT_EQ(run_cli("compare domains/tower3.yaml --population 1 --out " + dir).exit_code, 2);
  EXPECT_EQ(run_cli("compare domains/tower3.yaml --action-failure 1.5 --out " + dir).exit_code, 2);
  const auto world = run_cli("compare domains/tower3.yaml --world nowhere --out " + dir);
  EXPECT_EQ(world.exit_code, 2);
  EXPECT_NE(world.err.find("unknown world"), std::string::npos) << world.err;
  EXPECT_EQ(run_cli("compare domains/tower3.yaml --drop 0.2 --out " + dir).exit_code, 2);  // no bricks to drop
  EXPECT_FALSE(std::filesystem::exists(dir + "/report.md"));
}

TEST(CliCompare, NoPlanExitsThreeAfterComparingTheUnseededGa) {
  const std::string path = ::testing::TempDir() + "compare_unreachable.yaml";
  {
    std::ofstream out(path);
    out << "domain: stuck\ntypes:\n  block: [a, b]\npredicates:\n  on: [block, block]\n  clear: [block]\n"
           "actions:\n  touch:\n    params: {x: block}\n    pre: [clear(x)]\n    add: [clear(x)]\n    del: []\n"
           "init: [clear(a), clear(b)]\ngoal: [on(a, b)]\n";
  }
  const std::string dir = ::testing::TempDir() + "compare_no_plan_" + std::to_string(::getpid());
  const auto r = run_cli("compare " + path + " --runs 2 --generations 5 --episodes 5 --out " + dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("no action adds it"), std::string::npos) << r.err;
  const auto rows = parse_csv(read_all(dir + "/comparison.csv"));
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) EXPECT_EQ(row.at("method"), "ga_random");
  const auto j = nlohmann::json::parse(read_all(dir + "/comparison.json"));
  EXPECT_EQ(j["planner"]["status"], "unreachable");
  EXPECT_NE(read_all(dir + "/report.md").find("The planner found no plan"), std::string::npos);
  EXPECT_EQ(read_all(dir + "/cost_vs_episodes.gp").find("planner_cost"), std::string::npos);
}

// A directory that holds a comparison's files (or the user's own report.md) is not written over
// without --force.
TEST(CliCompare, AnEarlierReportIsReplacedOnlyWithForce) {
  const std::string dir = ::testing::TempDir() + "compare_force_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/report.md") << "important\n";
  const std::string args =
      "compare domains/tower3.yaml --runs 1 --generations 2 --population 4 --episodes 3 --out " + dir;
  auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("report.md exists; give --force"), std::string::npos) << r.err;
  EXPECT_EQ(read_all(dir + "/report.md"), "important\n");
  r = run_cli(args + " --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_all(dir + "/report.md"), "important\n");
  std::filesystem::remove_all(dir);
}

TEST(CliCompare, MissingGnuplotExitsOneButKeepsTheTables) {
  const std::string dir = ::testing::TempDir() + "compare_no_gnuplot_" + std::to_string(::getpid());
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);  // the binary's path is absolute; gnuplot is not found
  const auto r = run_cli("compare domains/tower3.yaml --runs 1 --generations 5 --episodes 5 --out " + dir);
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_EQ(parse_csv(read_all(dir + "/comparison.csv")).size(), 3u);
  EXPECT_TRUE(nlohmann::json::parse(read_all(dir + "/comparison.json"))["plots"].empty());
  EXPECT_FALSE(std::filesystem::exists(dir + "/cost_vs_episodes.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/cost_vs_episodes.gp"));  // the script is there to run by hand
}

}  // namespace
// compare's GA arms are evolve --from planner|random with the same seed and settings: the same
// problem (goal-distance term included) and the same operators, so the same best tree.
TEST(CliCompare, EachGaArmIsEvolveWithTheSameSeedAndSettings) {
  const std::string settings = "--generations 8 --population 8 --action-failure 0.1 --threads 1 ";
  const std::string dir = ::testing::TempDir() + "compare_as_evolve_" + std::to_string(::getpid());
  const auto compared = run_cli("compare domains/tower3.yaml --runs 1 --episodes 5 --seed 11 --ga-episodes 3 " +
                                settings + "-q --json --out " + dir);
  ASSERT_EQ(compared.exit_code, 0) << compared.err;
  const auto j = nlohmann::json::parse(compared.out);
  int arms = 0;
  for (const auto& row : j["results"]) {
    const std::string method = row["method"];
    if (method == "planner") continue;
    ++arms;
    const std::string from = method == "ga_seeded" ? "planner" : "random";
    const auto evolved = run_cli("evolve domains/tower3.yaml --from " + from + " --episodes 3 " + settings + "--seed " +
                                 std::to_string(row["seed"].get<std::uint64_t>()) + " -q --json");
    ASSERT_EQ(evolved.exit_code, 0) << evolved.err;
    const auto e = nlohmann::json::parse(evolved.out);
    EXPECT_EQ(e["best_genome"], row["genome"]) << method;
    EXPECT_DOUBLE_EQ(e["best_cost"].get<double>(), row["ga_fitness"].get<double>()) << method;
    EXPECT_EQ(e["evaluations"], row["evaluations"]) << method;
  }
  EXPECT_EQ(arms, 2);
  // The configuration holds the seed every run's seed derives from, not the last run's.
  EXPECT_EQ(j["ga"]["config"]["seed"], 11);
}

}  // namespace btforge
