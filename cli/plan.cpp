// btforge plan DOMAIN: build a reactive tree with PA-BT, or from a complete search's plan when
// PA-BT gives up (btforge/planner/solve.hpp).
#include <algorithm>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btforge/bt/json.hpp"
#include "btforge/bt/genome.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "cli/flag_checks.hpp"
#include "cli/full_binary.hpp"
#include "cli/planning.hpp"
#include "cli/progress.hpp"
#include "cli/tree_output.hpp"
#include "btforge/io/atomic_file.hpp"
#include "btforge/io/interrupt.hpp"
#include "btforge/planner/search/search.hpp"
#include "btforge/io/text.hpp"

namespace btforge::cli {

namespace {

// The plan text to stdout, or to FILE by the same safe replacement as every tree format.
int write_plan_output(const std::string& content, const std::string& output) {
  if (output.empty() || output == "-") {
    std::cout.write(content.data(), static_cast<std::streamsize>(content.size()));
    std::cout.flush();
    return std::cout ? kExitOk : kExitRuntime;
  }
  if (!output_path_ok(output)) return kExitInvalid;
  if (std::string error = io::write_file_atomically(output, content); !error.empty()) {
    std::cerr << "btforge: error: " << error << '\n';
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace

CommandRun add_plan_command(CLI::App& app) {
  struct Options {
    std::string domain, problem, format = "text", output, method = "auto";
    std::uint64_t max_states = planner::SearchLimits{}.max_states;
    bool json = false, retry_failed_steps = false;
    int depth = 0;
    std::size_t max_ground = model::GroundLimits::kDefaultMaxGroundActions;
    std::size_t max_variants = model::GroundLimits{}.max_effect_variants;
    planner::Limits limits;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub =
      app.add_subcommand("plan", "Plan a reactive tree for the domain's goal (PA-BT, then a complete search)");
  add_domain_arguments(*sub, opt->domain, opt->problem);
  sub->add_option("--format", opt->format,
                  "text, genome, json, dot, xml, png, svg, html (collapsible, searchable page) or plan (the "
                  "executed actions, IPC-style, with their cost)")
      ->capture_default_str()
      ->transform(one_of([] {
        auto formats = tree_output_formats();
        formats.push_back("plan");  // the executed actions, IPC-style
        return formats;
      }()));
  sub->add_option("-o,--output", opt->output, "Write the tree to FILE instead of stdout");
  add_depth_option(*sub, opt->depth);
  sub->add_flag("--json", opt->json, "Print statistics and the tree as JSON on stdout");
  sub->add_option("--max-expansions", opt->limits.max_expansions, "Planner bound: condition expansions")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option("--max-seconds", opt->limits.max_seconds,
                  "Planner safety net: CPU seconds (the budgets are counted work; --json's time_limits "
                  "counts the nets that fired)")
      ->capture_default_str()
      ->check(positive_seconds());
  sub->add_option("--method", opt->method,
                  "auto: PA-BT, the search's tree when PA-BT gives up or plans much longer; pabt: PA-BT only; "
                  "search: the complete search only")
      ->capture_default_str()
      ->transform(one_of({"auto", "pabt", "search"}));
  sub->add_option("--max-states", opt->max_states, "Search bound: distinct states stored")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option(
         "--max-variants", opt->max_variants,
         "Most variants one ground action's conditional effects compile into; past it they stay native (one leaf)")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000));
  sub->add_flag("--retry-failed-steps", opt->retry_failed_steps,
                "Leave PA-BT's fallback branch out where the plan's tree acts in every state it would: a step "
                "that fails at random is retried next tick instead of a costlier route taken now (cheaper ticked "
                "until the goal; Failure at once ticked until the status, as in BehaviorTree.CPP). The branch "
                "stays when one of its actions is outside the plan's regression, or the task has derived "
                "predicates or conditional effects; a note says so");
  return [opt]() {
    // Nothing is read or written yet: a format the lean front does not write goes to btforge-full.
    const bool plan_format = opt->format == "plan";
    if (!plan_format && !tree_output_available(opt->format)) return run_full_binary();
    auto loaded = load_domain(opt->domain, opt->max_ground, opt->problem, opt->max_variants);
    if (!loaded || !scene_reads(loaded->domain())) return kExitInvalid;
    planner::SolveOptions options;
    options.limits = opt->limits;
    // --max-seconds is a wall on the whole process's CPU time (what RLIMIT_CPU counts): reading
    // and grounding have taken their part of it already.
    options.limits.max_seconds =
        std::max(0.01, opt->limits.max_seconds - static_cast<double>(std::clock()) / CLOCKS_PER_SEC);
    options.retry_covered_steps = opt->retry_failed_steps;
    options.search.max_seconds = options.limits.max_seconds;
    options.search.max_states = opt->max_states;
    options.use_pabt = opt->method != "search";
    options.use_search = opt->method != "pabt";
    options.quality_check = opt->method == "auto";
    // A long solve is not silent on a terminal: the stage and the work so far, redrawn in place
    // (run's line, cli/progress.hpp). Elsewhere (a pipe, a log) nothing: stderr keeps only the
    // summary and the notes. A signal still ends the process at once; its note starts a line.
    ProgressStyle style = progress_style(false);
    style.enabled = style.terminal;
    ProgressReporter progress(std::cerr, style, "plan: work", 0);
    if (style.enabled) {
      options.progress = [&progress](const planner::SolveProgress& p) {
        progress.update(p.work, [&p] { return std::string(p.stage); });
      };
      io::set_interrupt_stderr_note("\nbtforge plan: interrupted\n");
    }
    const planner::Result result = solve_domain(*loaded, options);
    progress.finish();
    if (style.enabled) io::set_interrupt_stderr_note("btforge plan: interrupted\n");
    const planner::Statistics& s = result.stats;
    const bt::Vocabulary& vocabulary = loaded->grounded.vocabulary;
    const bool solved = result.status == planner::Status::Solved;
    // The plan the tree stands for: the actions it executes from init, and their cost.
    const planner::Problem problem = planner::Problem::from_grounded(loaded->grounded);
    const std::vector<model::ActionId> executed =
        solved ? planner::executed_plan(problem, result.tree) : std::vector<model::ActionId>{};
    const std::uint64_t cost = planner::plan_cost(loaded->grounded, executed);
    const std::size_t plan_length = result.plan_length;
    const std::size_t executed_count = s.executed_actions;
    // --retry-failed-steps leaves PA-BT's branch out only where the plan's tree covers it; the
    // user is told when it changed nothing, and why.
    std::string retry_unused;
    if (opt->retry_failed_steps && solved) {
      if (!result.fallback_kept.empty())
        retry_unused = "PA-BT's branch kept (" + result.fallback_kept + ")";
      else if (!options.use_pabt)
        retry_unused = "the tree has no PA-BT branch (--method search)";
      else if (result.method.rfind("pabt", 0) == 0)
        retry_unused = "the tree is PA-BT's own, with no search plan's tree before it";
    }

    // What text mode notes on stderr, which --json's `notes` repeats.
    std::vector<std::string> notes;
    if (solved && !result.pabt_stopped.empty())
      notes.push_back("PA-BT made no tree (" + result.pabt_stopped + "); the tree is the complete search's (" +
                      result.method + ")");
    if (!retry_unused.empty()) notes.push_back("--retry-failed-steps changed nothing: " + retry_unused);

    if (opt->json) {
      nlohmann::json out = {{"status", planner::to_string(result.status)},
                            {"method", result.method},
                            {"plan_length", plan_length},
                            {"nodes", s.nodes},
                            {"depth", s.depth},
                            {"planning_seconds", s.planning_seconds},
                            {"wall_seconds", s.wall_seconds},
                            {"expansions", s.expansions},
                            {"conflicts_resolved", s.conflicts_resolved},
                            {"alternatives_pruned", s.alternatives_pruned},
                            {"rounds", s.rounds},
                            {"searches", s.searches},
                            {"time_limits", s.time_limits},
                            {"work", s.work},
                            {"search_work", s.search_work},
                            {"failure_closure",
                             {{"ran", s.closure_ran},
                              {"complete", s.closure_complete},
                              {"holes_found", s.holes_found},
                              {"holes_closed", s.holes_closed},
                              {"holes_left", s.holes_left},
                              {"work", s.closure_work}}},
                            {"executed_actions", executed_count},
                            {"action_costs", planner::has_action_costs(loaded->grounded)},
                            {"notes", notes}};
      out.update(task_json(loaded->domain(), opt->domain, opt->problem));
      if (opt->retry_failed_steps && solved) {
        out["retry_failed_steps"] = {{"applied", retry_unused.empty()}};
        if (!retry_unused.empty()) out["retry_failed_steps"]["why_not"] = retry_unused;
      }
      if (solved) out["plan_cost"] = cost;
      if (solved) {
        out["genome"] = bt::to_genome(result.tree, vocabulary);
        out["tree"] = bt::to_json(result.tree, vocabulary);
      } else {
        out["reason"] = result.reason;
      }
      std::cout << io::dump_json(out, 2) << '\n';
    }
    if (!solved) return kExitNoPlan;
    if (!opt->output.empty() || !opt->json) {
      if (plan_format) {
        if (const int code = write_plan_output(ipc_plan_text(loaded->grounded, executed), opt->output); code != kExitOk)
          return code;
      } else if (const int code = write_tree_output(result.tree, vocabulary, opt->format, opt->output, {}, opt->depth,
                                                    task_label(loaded->domain()));
                 code != kExitOk) {
        return code;
      }
      std::cerr << task_label(loaded->domain()) << ": planned (" << result.method << ") " << s.nodes << " nodes, depth "
                << s.depth << ", " << s.expansions << " expansions, " << s.conflicts_resolved
                << " conflicts resolved in " << std::fixed << std::setprecision(3) << s.planning_seconds * 1000.0
                << " ms CPU; executes " << executed_count << " actions from init, cost " << cost << '\n';
      for (const std::string& note : notes) std::cerr << "btforge: note: " << note << '\n';
    }
    return kExitOk;
  };
}

}  // namespace btforge::cli
