#include "btforge/ga/config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <tuple>
#include <utility>

#include "btforge/bt/genome.hpp"
#include "btforge/io/text.hpp"
#include "btforge/model/yaml_location.hpp"
#include "btforge/model/yaml_scalars.hpp"
#include "btforge/model/yaml_section.hpp"

namespace btforge::ga {

const char* to_string(SelectionMethod m) { return m == SelectionMethod::Tournament ? "tournament" : "elitist"; }

const char* to_string(Seeding s) {
  switch (s) {
    case Seeding::Planner: return "planner";
    case Seeding::Random: return "random";
    case Seeding::Mixed: return "mixed";
  }
  return "?";
}

const char* to_string(Objective o) { return o == Objective::Cost ? "cost" : "robust"; }

bool parse_objective(const std::string& text, Objective& out) {
  if (text == "cost") {
    out = Objective::Cost;
    return true;
  }
  if (text == "robust") {
    out = Objective::Robust;
    return true;
  }
  return false;
}

bool parse_selection(const std::string& text, SelectionMethod& out) {
  if (text == "tournament") {
    out = SelectionMethod::Tournament;
    return true;
  }
  if (text == "elitist" || text == "elitism") {
    out = SelectionMethod::Elitist;
    return true;
  }
  return false;
}

bool parse_seeding(const std::string& text, Seeding& out) {
  if (text == "planner") {
    out = Seeding::Planner;
    return true;
  }
  if (text == "random") {
    out = Seeding::Random;
    return true;
  }
  if (text == "mixed") {
    out = Seeding::Mixed;
    return true;
  }
  return false;
}

void GaConfig::set_population(int p) {
  elites = std::max(1, static_cast<int>(std::lround(0.1 * p)));
  if (elites > p) elites = p;
  const int rest = p - elites;
  crossovers = (rest / 2) & ~1;
  mutations = rest - crossovers;
}

std::vector<std::string> validate(const GaConfig& c) {
  std::vector<std::string> e;
  const auto max = [](long long bound) { return std::to_string(bound); };
  if (c.elites < 0 || c.crossovers < 0 || c.mutations < 0) e.push_back("elites, crossovers and mutations must be >= 0");
  const long long population = static_cast<long long>(c.elites) + c.crossovers + c.mutations;  // no int overflow
  if (population < 2) e.push_back("population (elites + crossovers + mutations) must be at least 2");
  if (population > kMaxPopulation)
    e.push_back("population (elites + crossovers + mutations) must be at most " + max(kMaxPopulation));
  if (c.generations < 1) e.push_back("generations must be at least 1");
  if (c.generations > kMaxGenerations) e.push_back("generations must be at most " + max(kMaxGenerations));
  if (c.min_length < 1) e.push_back("min_length must be at least 1");
  if (c.start_length < 2) e.push_back("start_length must be at least 2 (a control node and a child)");
  if (c.min_length > kMaxGenomeLength || c.start_length > kMaxGenomeLength)
    e.push_back("min_length and start_length must be at most " + max(kMaxGenomeLength));
  auto prob = [&](double p, const char* name) {
    if (!(p >= 0.0 && p <= 1.0)) e.push_back(std::string(name) + " must be within 0..1");
  };
  prob(c.p_add, "p_add");
  prob(c.p_delete, "p_delete");
  prob(c.p_control, "p_control");
  prob(c.p_up_node, "p_up_node");
  prob(c.p_guarded, "p_guarded");
  prob(c.p_subtree, "p_subtree");
  prob(c.p_front, "p_front");
  prob(c.p_observed, "p_observed");
  prob(c.p_prune, "p_prune");
  if (c.p_guarded + c.p_subtree > 1.0) e.push_back("p_guarded + p_subtree must be at most 1");
  if (c.p_add + c.p_delete > 1.0 + 1e-12) e.push_back("p_add + p_delete must not exceed 1");
  if (c.control_nodes.empty()) e.push_back("control_nodes must list at least one control node");
  for (const auto& t : c.control_nodes)
    if (!bt::is_control_word(t)) e.push_back("control node '" + t + "' is not one of s f p pM sm fm");
  if (c.attempts < 1 || c.attempts > kMaxAttempts) e.push_back("attempts must be from 1 to " + max(kMaxAttempts));
  if (c.cache_generations < 0) e.push_back("cache_generations must be >= 0");
  if (c.episodes < 1 || c.episodes > kMaxEpisodes) e.push_back("episodes must be from 1 to " + max(kMaxEpisodes));
  if (c.max_episodes < 0 || c.max_episodes > 4 * kMaxEpisodes)
    e.push_back("max_episodes must be from 0 to " + max(4 * kMaxEpisodes));
  if (c.max_episodes > 0 && c.max_episodes < c.episodes) e.push_back("max_episodes must be >= episodes");
  if (c.max_ticks < 1 || c.max_ticks > kMaxTicks) e.push_back("max_ticks must be from 1 to " + max(kMaxTicks));
  if (!(c.distance_weight >= 0.0 && std::isfinite(c.distance_weight))) e.push_back("distance_weight must be >= 0");
  prob(c.pose_weight, "pose_weight");
  if (c.threads < 0 || c.threads > kMaxThreads) e.push_back("threads must be from 0 to " + max(kMaxThreads));
  return e;
}

namespace {

// A ga: section that gives the population and some of elites, crossovers and mutations: the parts
// given are kept, those left out share what remains as set_population would split it, and parts
// that cannot add up to the population are an error (the message; "" when they fit), never a
// silent rescale.
std::string split_population(int p, const std::set<std::string>& given, GaConfig& c) {
  const bool e = given.count("elites") > 0, x = given.count("crossovers") > 0, m = given.count("mutations") > 0;
  if (!e && !x && !m) {
    c.set_population(p);
    return "";
  }
  const long long sum = (e ? c.elites : 0LL) + (x ? c.crossovers : 0LL) + (m ? c.mutations : 0LL);
  const auto parts = [&] {
    std::string names, values;
    for (const auto& [is_given, name, value] :
         {std::tuple{e, "elites", c.elites}, std::tuple{x, "crossovers", c.crossovers},
          std::tuple{m, "mutations", c.mutations}}) {
      if (!is_given) continue;
      names += (names.empty() ? "" : " + ") + std::string(name);
      values += (values.empty() ? "" : " + ") + std::to_string(value);
    }
    return names + " = " + values + (values == std::to_string(sum) ? "" : " = " + std::to_string(sum));
  };
  if (sum > p || (e && x && m && sum != p))
    return "ga.population is " + std::to_string(p) + " but " + parts() +
           " (population = elites + crossovers + mutations): make them agree, or leave population out";
  // The last part left out takes what remains.
  long long rest = p - sum;
  if (!e) {
    GaConfig split;
    split.set_population(p);
    c.elites = static_cast<int>(x && m ? rest : std::min<long long>(rest, split.elites));
    rest -= c.elites;
  }
  if (!x) {
    c.crossovers = static_cast<int>(m ? rest : (rest / 2) & ~1LL);
    rest -= c.crossovers;
  }
  if (!m) c.mutations = static_cast<int>(rest);
  return "";
}

}  // namespace

ConfigParse read_ga_config(const YAML::Node& ga, const std::string& file, GaConfig base) {
  ConfigParse out;
  out.config = base;
  if (!ga.IsDefined() || ga.IsNull()) return out;
  auto error = [&](const YAML::Node& at, std::string message) {
    out.diagnostics.push_back({model::Severity::Error, model::location_of(at, file), std::move(message)});
  };
  if (!ga.IsMap()) {
    error(ga, "'ga' must be a mapping of hyper-parameters");
    return out;
  }
  GaConfig& c = out.config;
  std::optional<std::pair<int, YAML::Node>> population;  // applied after the loop: keys come in any order
  for (const auto& kv : ga) {
    if (!kv.first.IsScalar()) {
      error(kv.first, "a ga: key is a parameter name, not a " + std::string(kv.first.IsSequence() ? "list"
                                                                            : kv.first.IsMap()    ? "mapping"
                                                                                                  : "null"));
      continue;
    }
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    out.given.insert(key);
    // The range in the message, so the fix is in it.
    auto as_int = [&](int& dst, long long lo, long long hi) {
      // Decimal digits, as the flags read them: yaml-cpp's as<long long> takes "010" as octal
      // eight and "0x10" as sixteen. Every lower bound here is 0 or more, so no sign is needed.
      std::uint64_t x = 0;
      if (!v.IsScalar() || !io::decimal_whole(v.Scalar(), x) || x < static_cast<std::uint64_t>(lo) ||
          x > static_cast<std::uint64_t>(hi)) {
        error(v, "ga." + key + " must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
        return;
      }
      dst = static_cast<int>(x);
    };
    auto as_u64 = [&](std::uint64_t& dst, unsigned long long lo, unsigned long long hi) {
      std::uint64_t x = 0;
      if (!v.IsScalar() || !io::decimal_whole(v.Scalar(), x)) {
        error(v, "ga." + key + " must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
        return;
      }
      if (x < lo || x > hi) {
        error(v, "ga." + key + " must be from " + std::to_string(lo) + " to " + std::to_string(hi));
        return;
      }
      dst = x;
    };
    auto as_prob = [&](double& dst) {
      double x = 0;
      if (!model::parse_number(v, x)) {
        error(v, "ga." + key + " must be a number");
        return;
      }
      if (!(x >= 0.0 && x <= 1.0)) {
        error(v, "ga." + key + " must be a probability within 0..1");
        return;
      }
      dst = x;
    };
    auto as_nonnegative = [&](double& dst) {
      double x = 0;
      if (!model::parse_number(v, x)) {
        error(v, "ga." + key + " must be a number");
        return;
      }
      if (!(x >= 0.0)) {
        error(v, "ga." + key + " must be a number >= 0");
        return;
      }
      dst = x;
    };
    auto as_bool = [&](bool& dst) {
      // `true` or `false` only, as an action's `distinct:` (yaml-cpp would also take yes/off).
      if (!model::parse_bool(v, dst)) error(v, "ga." + key + " must be true or false");
    };
    if (key == "population") {
      int p = 0;
      const auto before = out.diagnostics.size();
      as_int(p, 2, kMaxPopulation);
      if (out.diagnostics.size() == before) population = {p, v};
    } else if (key == "elites") {
      as_int(c.elites, 0, kMaxPopulation);
    } else if (key == "crossovers") {
      as_int(c.crossovers, 0, kMaxPopulation);
    } else if (key == "mutations") {
      as_int(c.mutations, 0, kMaxPopulation);
    } else if (key == "generations") {
      as_int(c.generations, 1, kMaxGenerations);
    } else if (key == "start_length") {
      as_int(c.start_length, 2, kMaxGenomeLength);
    } else if (key == "min_length") {
      as_int(c.min_length, 1, kMaxGenomeLength);
    } else if (key == "p_add") {
      as_prob(c.p_add);
    } else if (key == "p_delete") {
      as_prob(c.p_delete);
    } else if (key == "p_control") {
      as_prob(c.p_control);
    } else if (key == "p_up_node") {
      as_prob(c.p_up_node);
    } else if (key == "p_guarded") {
      as_prob(c.p_guarded);
    } else if (key == "p_subtree") {
      as_prob(c.p_subtree);
    } else if (key == "p_front") {
      as_prob(c.p_front);
    } else if (key == "p_observed") {
      as_prob(c.p_observed);
    } else if (key == "p_prune") {
      as_prob(c.p_prune);
    } else if (key == "parsimony") {
      as_nonnegative(c.parsimony);
    } else if (key == "switch_same_kind") {
      as_bool(c.switch_same_kind);
    } else if (key == "prune_flattens") {
      as_bool(c.prune_flattens);
    } else if (key == "control_nodes") {
      if (!v.IsSequence() || v.size() == 0) {
        error(v, "ga.control_nodes must be a non-empty list such as [s, f]");
        continue;
      }
      c.control_nodes.clear();
      for (const auto& item : v) {
        std::string t = item.IsScalar() ? item.Scalar() : std::string();
        if (!t.empty() && t.back() == '(') t.pop_back();
        if (!bt::is_control_word(t)) {
          error(item, "ga.control_nodes: '" + (item.IsScalar() ? item.Scalar() : std::string("?")) +
                          "' is not one of s f p pM sm fm");
          continue;
        }
        c.control_nodes.push_back(t);
      }
    } else if (key == "selection") {
      if (!v.IsScalar() || !parse_selection(v.Scalar(), c.selection))
        error(v, "ga.selection must be tournament or elitist");
    } else if (key == "from") {
      if (!v.IsScalar() || !parse_seeding(v.Scalar(), c.from)) error(v, "ga.from must be planner, random or mixed");
    } else if (key == "objective") {
      if (!v.IsScalar() || !parse_objective(v.Scalar(), c.objective)) error(v, "ga.objective must be cost or robust");
    } else if (key == "keep_baseline") {
      as_bool(c.keep_baseline);
    } else if (key == "allow_identical") {
      as_bool(c.allow_identical);
    } else if (key == "attempts") {
      as_int(c.attempts, 1, kMaxAttempts);
    } else if (key == "episodes") {
      as_int(c.episodes, 1, kMaxEpisodes);
    } else if (key == "max_episodes") {
      as_int(c.max_episodes, 0, 4LL * kMaxEpisodes);
    } else if (key == "max_ticks") {
      as_u64(c.max_ticks, 1, kMaxTicks);
    } else if (key == "until") {
      if (!v.IsScalar() || !sim::parse_until(v.Scalar(), c.until)) error(v, "ga.until must be goal or status");
    } else if (key == "cache_generations") {
      as_int(c.cache_generations, 0, 1'000'000);
    } else if (key == "distance_weight") {
      as_nonnegative(c.distance_weight);
    } else if (key == "pose_weight") {
      as_prob(c.pose_weight);
    } else if (key == "threads") {
      as_int(c.threads, 0, kMaxThreads);
    } else if (key == "seed") {
      as_u64(c.seed, 0, ~0ull);
    } else {
      error(kv.first, "unknown ga parameter '" + key +
                          "' (known: population elites crossovers mutations generations start_length min_length p_add "
                          "p_delete p_control p_up_node p_guarded p_subtree p_prune prune_flattens p_front p_observed "
                          "switch_same_kind "
                          "parsimony "
                          "control_nodes selection from objective keep_baseline "
                          "allow_identical attempts episodes max_episodes max_ticks until distance_weight pose_weight "
                          "cache_generations threads seed)");
    }
  }
  if (out.ok() && population)
    if (std::string m = split_population(population->first, out.given, c); !m.empty()) error(population->second, m);
  if (out.ok()) {
    for (const std::string& m : validate(c)) error(ga, "ga: " + m);
  }
  return out;
}

GaConfig scratch_operators(GaConfig base) {
  base.p_guarded = 0.9;
  base.p_front = 0.9;
  // Half the guards are conditions the parent's episode made true: tower3 P32 x 200 from scratch
  // 11 -> 20 of 20 seeds (bench/RESULTS.md).
  base.p_observed = 0.5;
  base.parsimony = 0.01;
  // Nearly every draw is a guarded insertion; the few left stay the thesis's one-gene steps, as
  // measured (bench/RESULTS.md).
  base.p_prune = 0.0;
  return base;
}

bool chose_operators(const ConfigParse& parsed) {
  for (const char* key : {"p_guarded", "p_subtree", "p_prune", "prune_flattens", "p_front", "p_observed",
                          "switch_same_kind", "parsimony"})
    if (parsed.given.count(key)) return true;
  return false;
}

GaConfig with_start_operators(const ConfigParse& parsed, GaConfig config) {
  if (config.from == Seeding::Random && !chose_operators(parsed)) return scratch_operators(config);
  return config;
}

ConfigParse read_ga_config(const model::Domain& domain) {
  return read_ga_config(model::yaml_of(domain.ga), domain.file);
}

nlohmann::json to_json(const GaConfig& c) {
  return nlohmann::json{
      {"elites", c.elites},
      {"crossovers", c.crossovers},
      {"mutations", c.mutations},
      {"generations", c.generations},
      {"start_length", c.start_length},
      {"min_length", c.min_length},
      {"p_add", c.p_add},
      {"p_delete", c.p_delete},
      {"p_control", c.p_control},
      {"p_up_node", c.p_up_node},
      {"p_guarded", c.p_guarded},
      {"p_subtree", c.p_subtree},
      {"p_front", c.p_front},
      {"p_observed", c.p_observed},
      {"p_prune", c.p_prune},
      {"prune_flattens", c.prune_flattens},
      {"switch_same_kind", c.switch_same_kind},
      {"parsimony", c.parsimony},
      {"control_nodes", c.control_nodes},
      {"selection", to_string(c.selection)},
      {"from", to_string(c.from)},
      {"objective", to_string(c.objective)},
      {"keep_baseline", c.keep_baseline},
      {"replan", c.replan},
      {"allow_identical", c.allow_identical},
      {"attempts", c.attempts},
      {"episodes", c.episodes},
      {"max_episodes", c.max_episodes},
      {"max_ticks", c.max_ticks},
      {"until", sim::to_string(c.until)},
      {"distance_weight", c.distance_weight},
      {"pose_weight", c.pose_weight},
      {"cache_generations", c.cache_generations},
      {"threads", c.threads},
      {"seed", c.seed},
  };
}

GaConfig config_from_json(const nlohmann::json& j) {
  GaConfig c;
  c.elites = j.at("elites").get<int>();
  c.crossovers = j.at("crossovers").get<int>();
  c.mutations = j.at("mutations").get<int>();
  c.generations = j.at("generations").get<int>();
  c.start_length = j.at("start_length").get<int>();
  c.min_length = j.at("min_length").get<int>();
  c.p_add = j.at("p_add").get<double>();
  c.p_delete = j.at("p_delete").get<double>();
  c.p_control = j.at("p_control").get<double>();
  c.p_up_node = j.at("p_up_node").get<double>();
  // Checkpoints made before these operators ran without them.
  if (j.contains("p_guarded")) c.p_guarded = j.at("p_guarded").get<double>();
  if (j.contains("p_subtree")) c.p_subtree = j.at("p_subtree").get<double>();
  if (j.contains("p_front")) c.p_front = j.at("p_front").get<double>();
  c.p_observed = j.contains("p_observed") ? j.at("p_observed").get<double>() : 0.0;
  // Checkpoints made before the pruning mutations ran without them.
  c.p_prune = j.contains("p_prune") ? j.at("p_prune").get<double>() : 0.0;
  c.prune_flattens = j.contains("prune_flattens") && j.at("prune_flattens").get<bool>();
  if (j.contains("switch_same_kind")) c.switch_same_kind = j.at("switch_same_kind").get<bool>();
  if (j.contains("parsimony")) c.parsimony = j.at("parsimony").get<double>();
  c.control_nodes = j.at("control_nodes").get<std::vector<std::string>>();
  if (!parse_selection(j.at("selection").get<std::string>(), c.selection))
    throw nlohmann::json::other_error::create(501, "bad selection", &j);
  if (!parse_seeding(j.at("from").get<std::string>(), c.from))
    throw nlohmann::json::other_error::create(501, "bad from", &j);
  if (j.contains("objective") && !parse_objective(j.at("objective").get<std::string>(), c.objective))
    throw nlohmann::json::other_error::create(501, "bad objective", &j);
  c.keep_baseline = j.at("keep_baseline").get<bool>();
  // Checkpoints made before the field was kept: their runs did not replan, or could not say.
  c.replan = j.contains("replan") && j.at("replan").get<bool>();
  c.allow_identical = j.at("allow_identical").get<bool>();
  c.attempts = j.at("attempts").get<int>();
  c.episodes = j.at("episodes").get<int>();
  c.max_episodes = j.at("max_episodes").get<int>();
  c.max_ticks = j.at("max_ticks").get<std::uint64_t>();
  if (j.contains("until") && !sim::parse_until(j.at("until").get<std::string>(), c.until))
    throw nlohmann::json::other_error::create(501, "bad until", &j);
  // Checkpoints made before the distance term had none: they resume without it.
  c.distance_weight = j.contains("distance_weight") ? j.at("distance_weight").get<double>() : 0.0;
  // And before the pose error's share below the goal: the full weight.
  c.pose_weight = j.contains("pose_weight") ? j.at("pose_weight").get<double>() : 1.0;
  // Likewise, checkpoints made before the cache had a bound keep every entry.
  c.cache_generations = j.contains("cache_generations") ? j.at("cache_generations").get<int>() : 0;
  c.threads = j.at("threads").get<int>();
  c.seed = j.at("seed").get<std::uint64_t>();
  return c;
}

}  // namespace btforge::ga
