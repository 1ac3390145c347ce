#include "btforge/ga/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_set>

#include <fcntl.h>
#include <unistd.h>

#include "btforge/io/atomic_file.hpp"
#include "btforge/io/input_file.hpp"
#include "btforge/io/interrupt.hpp"
#include "btforge/sim/seed.hpp"
#include "btforge/io/text.hpp"

namespace btforge::ga {

double RunState::cost_of(const std::string& genome) const {
  const CostStats* s = cache.find(genome);
  return s ? s->mean() : std::numeric_limits<double>::infinity();
}

namespace {

// Nodes of a canonical genome: its tokens except the up-nodes.
std::size_t genome_nodes(const std::string& genome) {
  std::size_t nodes = 0;
  bool in_token = false;
  for (std::size_t i = 0; i < genome.size(); ++i) {
    const bool space = genome[i] == ' ';
    if (!space && !in_token && genome[i] != ')') ++nodes;
    in_token = !space;
  }
  return nodes;
}

}  // namespace

double RunState::fitness_of(const std::string& genome) const {
  const CostStats* s = cache.find(genome);
  if (!s) return std::numeric_limits<double>::infinity();
  // Below the goal the cost counts no nodes (btforge/ga/evaluation.cpp); a small weight here keeps
  // neutral growth from bloating the trees without making it lose every tournament.
  const double bloat = config.parsimony > 0.0 && s->goals_reached < s->episodes
                           ? config.parsimony * static_cast<double>(genome_nodes(genome))
                           : 0.0;
  if (config.objective == Objective::Cost) return s->mean() + bloat;
  return 1e12 * (1.0 - s->goal_rate()) + s->mean() + bloat;
}

void RunState::prune_cache() {
  if (config.cache_generations <= 0) return;
  const std::unordered_set<std::string> keep(population.begin(), population.end());
  cache.prune(static_cast<std::int64_t>(generation) - config.cache_generations + 1,
              [&](const std::string& g) { return keep.count(g) || g == best || (baseline && g == *baseline); });
}

std::string to_string(const WorldChoice& w) {
  // nlohmann writes the shortest text that reads back to the same double.
  auto number = [](double x) { return nlohmann::json(x).dump(); };
  return "the " + w.name + " world, drop " + number(w.disturbances.drop_probability) + ", knock " +
         number(w.disturbances.knock_probability) + ", action failure " +
         number(w.disturbances.action_failure_probability);
}

namespace {

constexpr const char* kFormat = "btforge-ga-checkpoint";
// Version 2 added the checksum. Version 1 files (no checksum) are refused: anyone could turn a
// run into one by deleting the checksum and then edit its journal unnoticed.
constexpr int kVersion = 2;
constexpr int kLegacyVersion = 1;
constexpr const char* kChecksumKey = ",\"checksum\":\"";

std::string hex64(std::uint64_t h) {
  static const char kHex[] = "0123456789abcdef";
  std::string out(16, '0');
  for (std::size_t k = out.size(); k-- > 0; h >>= 4) out[k] = kHex[h & 15];
  return out;
}

// The journal's running hash: each committed line folded into the previous value, so a save
// hashes only what it appends.
std::uint64_t journal_hash_step(std::uint64_t previous, std::string_view line) {
  return sim::stable_hash(hex64(previous) + std::string(line));
}

// JSON has no infinity (nlohmann writes null), yet a cost can overflow to it (sum_squares of
// costs above 1e154, a cost: weight of 1e308): the journal holds such numbers as the strings
// "inf", "-inf" and "nan" and reads them back, so the run can be resumed.
void encode_non_finite(nlohmann::json& j) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    const double x = j.get<double>();
    j = std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
  } else if (j.is_structured()) {
    for (auto& item : j) encode_non_finite(item);
  }
}

// The inverse, for every number field; genomes are text (a one-leaf genome may be "inf").
void decode_non_finite(nlohmann::json& j) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "genome" || it.key() == "best_genome") continue;
    nlohmann::json& v = it.value();
    if (v.is_object()) {
      decode_non_finite(v);
    } else if (v.is_string()) {
      const std::string t = v.get<std::string>();  // a copy: assigning to v frees the string
      if (t == "inf") v = std::numeric_limits<double>::infinity();
      if (t == "-inf") v = -std::numeric_limits<double>::infinity();
      if (t == "nan") v = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

nlohmann::json row_json(const GenerationStats& g) {
  return nlohmann::json{{"generation", g.generation},   {"best", g.best},
                        {"median", g.median},           {"mean", g.mean},
                        {"evaluations", g.evaluations}, {"cache_hits", g.cache_hits},
                        {"episodes", g.episodes},       {"wall_seconds", g.wall_seconds},
                        {"best_genome", g.best_genome}};
}

nlohmann::json world_json(const WorldChoice& w) {
  return nlohmann::json{{"name", w.name},
                        {"drop_probability", w.disturbances.drop_probability},
                        {"knock_probability", w.disturbances.knock_probability},
                        {"action_failure_probability", w.disturbances.action_failure_probability}};
}

WorldChoice world_from_json(const nlohmann::json& j) {
  WorldChoice w;
  w.name = j.at("name").get<std::string>();
  w.disturbances.drop_probability = j.at("drop_probability").get<double>();
  w.disturbances.knock_probability = j.at("knock_probability").get<double>();
  w.disturbances.action_failure_probability = j.at("action_failure_probability").get<double>();
  return w;
}

GenerationStats row_from_json(const nlohmann::json& j) {
  GenerationStats g;
  g.generation = j.at("generation").get<int>();
  g.best = j.at("best").get<double>();
  g.median = j.at("median").get<double>();
  g.mean = j.at("mean").get<double>();
  g.evaluations = j.at("evaluations").get<std::uint64_t>();
  g.cache_hits = j.at("cache_hits").get<std::uint64_t>();
  g.episodes = j.at("episodes").get<std::uint64_t>();
  g.wall_seconds = j.at("wall_seconds").get<double>();
  g.best_genome = j.at("best_genome").get<std::string>();
  return g;
}

}  // namespace

nlohmann::json to_json(const RunState& s) {
  const auto& r = s.rng.state();
  return nlohmann::json{
      {"format", kFormat},
      {"version", kVersion},
      {"config", to_json(s.config)},
      {"deterministic", s.deterministic},
      {"vocabulary_hash", s.vocabulary_hash},
      {"task_hash", s.task_hash},
      {"world", s.world ? world_json(*s.world) : nlohmann::json(nullptr)},
      {"held_out_episodes", s.held_out_episodes ? nlohmann::json(*s.held_out_episodes) : nlohmann::json(nullptr)},
      {"generation", s.generation},
      {"rng", {r[0], r[1], r[2], r[3]}},
      {"population", s.population},
      {"counters",
       {{"evaluations", s.counters.evaluations},
        {"cache_hits", s.counters.cache_hits},
        {"episodes", s.counters.episodes},
        {"wall_seconds", s.counters.wall_seconds}}},
      {"baseline", s.baseline ? nlohmann::json(*s.baseline) : nlohmann::json(nullptr)},
      {"best", s.best},
      {"journal",
       {{"file", kJournalFile},
        {"bytes", s.journal_bytes},
        {"rows", s.journaled_rows},
        {"cache_entries", s.cache.size()},
        {"hash", hex64(s.journal_hash)}}},
  };
}

std::string checkpoint_file_text(const nlohmann::json& body) {
  std::string text = io::dump_json(body);
  const std::string sum = hex64(sim::stable_hash(text));
  text.pop_back();  // the closing brace: the checksum goes last, outside what it sums
  return text + kChecksumKey + sum + "\"}";
}

RunState run_state_from_json(const nlohmann::json& j) {
  if (j.at("format").get<std::string>() != kFormat) throw std::runtime_error("not a btforge GA checkpoint");
  if (j.at("version") == kLegacyVersion)
    throw std::runtime_error(
        "checkpoint version 1 has no checksum, so its journal cannot be checked; btforge "
        "resumes version " +
        std::to_string(kVersion) + " only (start a new run)");
  if (!j.at("version").is_number_integer() || j.at("version").get<int>() != kVersion)
    throw std::runtime_error("checkpoint version " + j.at("version").dump() + " is not " + std::to_string(kVersion));
  RunState s;
  s.config = config_from_json(j.at("config"));
  s.deterministic = j.at("deterministic").get<bool>();
  s.vocabulary_hash = j.at("vocabulary_hash").get<std::uint64_t>();
  s.task_hash = j.contains("task_hash") ? j.at("task_hash").get<std::uint64_t>() : 0;
  // Absent in checkpoints written before the world was recorded: they still load.
  if (j.contains("world") && !j.at("world").is_null()) s.world = world_from_json(j.at("world"));
  if (j.contains("held_out_episodes") && !j.at("held_out_episodes").is_null())
    s.held_out_episodes = j.at("held_out_episodes").get<std::uint32_t>();
  s.generation = j.at("generation").get<int>();
  const auto& r = j.at("rng");
  s.rng.set_state({r.at(0).get<std::uint64_t>(), r.at(1).get<std::uint64_t>(), r.at(2).get<std::uint64_t>(),
                   r.at(3).get<std::uint64_t>()});
  s.population = j.at("population").get<std::vector<std::string>>();
  const auto& c = j.at("counters");
  s.counters.evaluations = c.at("evaluations").get<std::uint64_t>();
  s.counters.cache_hits = c.at("cache_hits").get<std::uint64_t>();
  s.counters.episodes = c.at("episodes").get<std::uint64_t>();
  s.counters.wall_seconds = c.at("wall_seconds").get<double>();
  if (!j.at("baseline").is_null()) s.baseline = j.at("baseline").get<std::string>();
  s.best = j.at("best").get<std::string>();
  s.journal_bytes = j.at("journal").at("bytes").get<std::uint64_t>();
  s.journaled_rows = j.at("journal").at("rows").get<std::size_t>();
  if (j.at("journal").contains("hash")) {
    const std::string h = j.at("journal").at("hash").get<std::string>();
    if (h.size() != 16 || h.find_first_not_of("0123456789abcdef") != std::string::npos)
      throw std::runtime_error("journal.hash is not 16 hex digits");
    s.journal_hash = std::stoull(h, nullptr, 16);
  }
  return s;
}

namespace {

std::string journal_path(const std::string& dir) { return (std::filesystem::path(dir) / kJournalFile).string(); }
std::string compact_path(const std::string& dir) { return (std::filesystem::path(dir) / kCompactJournalFile).string(); }

}  // namespace

std::string save_checkpoint(const std::string& dir, RunState& state, bool sync) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create directory " + dir + ": " + ec.message();
  // A commit loading found in the compacted file goes into place before anything is appended.
  if (state.journal_in_compact) {
    std::filesystem::rename(compact_path(dir), journal_path(dir), ec);
    if (ec) return "cannot rename " + compact_path(dir) + " to " + journal_path(dir) + ": " + ec.message();
    state.journal_in_compact = false;
  }
  std::string lines;
  std::uint64_t hash = state.journal_hash;
  auto add_line = [&](nlohmann::json j) {
    encode_non_finite(j);
    const std::string line = io::dump_json(j);
    hash = journal_hash_step(hash, line);
    lines += line;
    lines += '\n';
  };
  const std::vector<std::string> changes = state.cache.take_changes();
  const auto checkpoint = [&] {
    return io::write_file_atomically((std::filesystem::path(dir) / kCheckpointFile).string(),
                                     checkpoint_file_text(to_json(state)),
                                     sync ? io::Durability::Machine : io::Durability::Process);
  };
  // Decided by counts of the state alone, so a resumed run compacts where an uninterrupted one does.
  if (state.journal_cache_lines + changes.size() > 2 * state.cache.size() + kCompactSlack) {
    hash = kJournalHashStart;
    const nlohmann::json entries = state.cache.to_json();  // sorted by genome
    for (const auto& e : entries) add_line(nlohmann::json{{"cache", e}});
    for (const auto& row : state.history) add_line(nlohmann::json{{"generation", row_json(row)}});
    if (std::string e = io::write_file_atomically(compact_path(dir), lines,
                                                  sync ? io::Durability::Machine : io::Durability::Process);
        !e.empty())
      return e;
    state.journal_bytes = lines.size();
    state.journaled_rows = state.history.size();
    state.journal_hash = hash;
    state.journal_cache_lines = entries.size();
    if (std::string e = checkpoint(); !e.empty()) return e;
    std::filesystem::rename(compact_path(dir), journal_path(dir), ec);
    // The checkpoint commits the compacted file already: loading finds it under either name.
    if (ec) state.journal_in_compact = true;
    return {};
  }
  for (const std::string& genome : changes) {
    nlohmann::json e = to_json(*state.cache.find(genome));
    e["genome"] = genome;
    add_line(nlohmann::json{{"cache", std::move(e)}});
  }
  for (std::size_t k = state.journaled_rows; k < state.history.size(); ++k)
    add_line(nlohmann::json{{"generation", row_json(state.history[k])}});
  // Appended in place, cut to the committed length first (a killed save may have left more).
  if (std::string e = io::write_at_offset(journal_path(dir), state.journal_bytes, lines, sync); !e.empty()) return e;
  state.journal_bytes += lines.size();
  state.journaled_rows = state.history.size();
  state.journal_hash = hash;
  state.journal_cache_lines += changes.size();
  return checkpoint();
}

namespace {

// The semantic checks a parsed checkpoint must pass: what the flags and the GA would refuse, and
// what would crash or silently change the run. Empty when fine.
// Whether `given` holds an integer wherever `shape` (what btforge writes) does: nlohmann casts a
// float such as 6e19 or 1e99 to an integer type, undefined behaviour out of range (found by
// fuzz/fuzz_checkpoint.cpp), so a sealed file's float where a count goes must not reach get<>().
bool integers_where_integers_go(const nlohmann::json& given, const nlohmann::json& shape) {
  if (shape.is_number_integer()) return !given.is_number_float();
  if (shape.is_object() && given.is_object()) {
    for (auto it = given.begin(); it != given.end(); ++it)
      if (shape.contains(it.key()) && !integers_where_integers_go(it.value(), shape.at(it.key()))) return false;
  } else if (shape.is_array() && given.is_array() && !shape.empty()) {
    for (std::size_t k = 0; k < given.size(); ++k)
      if (!integers_where_integers_go(given[k], shape[std::min(k, shape.size() - 1)])) return false;
  }
  return true;
}

std::string state_problem(const RunState& s) {
  if (const auto problems = validate(s.config); !problems.empty()) return "config: " + problems.front();
  if (s.generation < 0 || s.generation >= s.config.generations)
    return "generation " + std::to_string(s.generation) + " is not in 0.." + std::to_string(s.config.generations - 1);
  if (s.journaled_rows != static_cast<std::size_t>(s.generation) + 1)
    return "journal.rows " + std::to_string(s.journaled_rows) + " is not generation + 1";
  if (s.population.size() != static_cast<std::size_t>(s.config.population()))
    return "the population holds " + std::to_string(s.population.size()) + " genomes, the config says " +
           std::to_string(s.config.population());
  if (s.best.empty()) return "no best genome";
  const auto& r = s.rng.state();
  if (r[0] == 0 && r[1] == 0 && r[2] == 0 && r[3] == 0) return "the random generator's state is all zero";
  if (!(s.counters.wall_seconds >= 0.0) || !std::isfinite(s.counters.wall_seconds))
    return "counters.wall_seconds is invalid";
  if (s.world) {
    if (s.world->name != "symbolic" && s.world->name != "physics") return "unknown world '" + s.world->name + "'";
    for (double p : {s.world->disturbances.drop_probability, s.world->disturbances.knock_probability,
                     s.world->disturbances.action_failure_probability})
      if (!(p >= 0.0 && p <= 1.0)) return "a world probability is not in [0, 1]";
  }
  if (s.held_out_episodes && *s.held_out_episodes > static_cast<std::uint32_t>(kMaxEpisodes))
    return "held_out_episodes " + std::to_string(*s.held_out_episodes) + " is above " + std::to_string(kMaxEpisodes);
  return {};
}

}  // namespace

CheckpointLoad load_checkpoint(const std::string& dir) {
  CheckpointLoad out;
  const std::string path = (std::filesystem::path(dir) / kCheckpointFile).string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    out.error = "cannot read " + path + ": no checkpoint there";
    return out;
  }
  // Through the input cap: a checkpoint.json linked to /dev/zero is an error, not all memory.
  std::string text;
  if (std::string e = io::read_input_file(path, text); !e.empty()) {
    out.error = path + ": " + e;
    return out;
  }
  auto damaged = [&](const std::string& file, const std::string& why) {
    out.error = "checkpoint damaged: " + file + ": " + why;
    return out;
  };
  RunState state;
  std::uint64_t cache_entries = 0;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    const bool sealed = j.is_object() && j.contains("version") && j.at("version") == kVersion;
    if (!sealed) state = run_state_from_json(j);  // throws: why this is not a checkpoint it resumes
    {
      // The checksum is the last key, over the text before it: any changed byte shows.
      const std::size_t at = text.rfind(kChecksumKey);
      const std::size_t digits = at == std::string::npos ? 0 : at + std::strlen(kChecksumKey);
      if (at == std::string::npos || text.size() != digits + 18 || text.compare(digits + 16, 2, "\"}") != 0)
        return damaged(path, "no checksum at its end");
      if (text.substr(digits, 16) != hex64(sim::stable_hash(text.substr(0, at) + "}")))
        return damaged(path, "its content does not match its checksum (edited or corrupted)");
    }
    {
      RunState shape;  // optional parts present, so that their numbers have a shape too
      shape.world = WorldChoice{};
      shape.held_out_episodes = 0;
      shape.baseline = "";
      const nlohmann::json shape_json = to_json(shape);
      if (j.is_object())
        for (auto it = j.begin(); it != j.end(); ++it)
          if (shape_json.contains(it.key()) && !integers_where_integers_go(it.value(), shape_json.at(it.key())))
            return damaged(path, "field '" + it.key() + "' does not hold a valid value");
    }
    state = run_state_from_json(j);
    // Every value must be what btforge writes, read back exactly: a float where a count goes, a
    // negative count, an unknown name or a missing key all differ in the round trip.
    nlohmann::json again = to_json(state);
    nlohmann::json given = j;
    given.erase("checksum");
    // Keys added since: a checkpoint without them resumes as it ran (config_from_json).
    for (const char* key : {"distance_weight", "cache_generations", "objective", "pose_weight", "p_prune",
                            "prune_flattens", "p_observed", "replan"})
      if (given.contains("config") && given["config"].is_object() && !given["config"].contains(key))
        again["config"].erase(key);
    if (!given.contains("task_hash")) again.erase("task_hash");
    if (!given.contains("held_out_episodes")) again.erase("held_out_episodes");
    // The cache is journaled: its size is checked once the journal is read.
    if (given.contains("journal") && given["journal"].contains("cache_entries")) {
      again["journal"]["cache_entries"] = given["journal"]["cache_entries"];
      if (!given["journal"]["cache_entries"].is_number_unsigned())
        return damaged(path, "field 'journal' does not hold a valid value");
      cache_entries = given["journal"]["cache_entries"].get<std::uint64_t>();
    }
    // Compared as text: nlohmann's == takes -1 and 18446744073709551615 for the same number.
    if (io::dump_json(again) != io::dump_json(given)) {
      for (auto it = given.begin(); it != given.end(); ++it)
        if (!again.contains(it.key()) || io::dump_json(again[it.key()]) != io::dump_json(it.value()))
          return damaged(path, "field '" + it.key() + "' does not hold a valid value");
      return damaged(path, "a field is missing or invalid");
    }
  } catch (const std::exception& e) {
    out.error = path + ": not a valid checkpoint: " + e.what();
    return out;
  }
  if (std::string why = state_problem(state); !why.empty()) return damaged(path, why);
  std::string jpath = journal_path(dir);
  std::string lines;
  // The committed bytes of `path` into `lines`; "" when they match the checkpoint's hash, else why
  // not (`is_damage`: the bytes are there but differ).
  const auto read_committed = [&](const std::string& path, bool& is_damage) -> std::string {
    is_damage = false;
    // The size first: journal.bytes comes from the file, and memory is allocated only for bytes
    // that are there (a journal.bytes of 2^46 must not end in std::bad_alloc).
    const bool regular = std::filesystem::is_regular_file(path, ec);  // before opening: a FIFO would block
    const auto journal_size = regular ? std::filesystem::file_size(path, ec) : 0;
    std::ifstream journal;
    if (regular) journal.open(path, std::ios::binary);
    const std::string shorter =
        path + ": shorter than the " + std::to_string(state.journal_bytes) + " bytes the checkpoint commits";
    if (!regular || ec || !journal || journal_size < state.journal_bytes) return shorter;
    lines.assign(static_cast<std::size_t>(state.journal_bytes), '\0');
    if (!journal.read(lines.data(), static_cast<std::streamsize>(lines.size()))) return shorter;
    // The hash before any value is read: an edited line is damage, and its values (1e99 where a
    // count goes) never reach a conversion unless the file was resealed.
    std::uint64_t hash = kJournalHashStart;
    for (std::size_t start = 0, end; start < lines.size() && (end = lines.find('\n', start)) != std::string::npos;
         start = end + 1)
      hash = journal_hash_step(hash, std::string_view(lines.data() + start, end - start));
    if (hash == state.journal_hash) return {};
    is_damage = true;
    return "its committed lines do not match the checkpoint's checksum (edited or corrupted)";
  };
  bool is_damage = false;
  if (std::string why = read_committed(jpath, is_damage); !why.empty()) {
    // A save killed between committing a compacted journal and renaming it into place.
    bool compact_damage = false;
    if (std::filesystem::exists(compact_path(dir), ec) && read_committed(compact_path(dir), compact_damage).empty()) {
      state.journal_in_compact = true;
      jpath = compact_path(dir);
    } else if (is_damage) {
      return damaged(jpath, why);
    } else {
      out.error = why;
      return out;
    }
  }
  std::size_t line_no = 0;
  try {
    std::size_t start = 0;
    while (start < lines.size()) {
      const std::size_t end = lines.find('\n', start);
      if (end == std::string::npos) throw std::runtime_error("unterminated last line");
      ++line_no;
      const std::string_view line(lines.data() + start, end - start);
      auto j = nlohmann::json::parse(line);
      decode_non_finite(j);
      static const nlohmann::json line_shape{{"cache", to_json(CostStats{})},
                                             {"generation", row_json(GenerationStats{})}};
      if (!integers_where_integers_go(j, line_shape)) throw std::runtime_error("a count that is not an integer");
      if (j.contains("cache")) {
        const auto& e = j.at("cache");
        state.cache.restore(e.at("genome").get<std::string>(), cost_stats_from_json(e));
        ++state.journal_cache_lines;
      } else {
        state.history.push_back(row_from_json(j.at("generation")));
      }
      start = end + 1;
    }
  } catch (const std::exception& e) {
    out.error = jpath + ":" + std::to_string(line_no) + ": not a valid journal line: " + e.what();
    return out;
  }
  if (state.history.size() != state.journaled_rows) {
    out.error = jpath + ": holds " + std::to_string(state.history.size()) + " generations, the checkpoint says " +
                std::to_string(state.journaled_rows);
    return out;
  }
  state.prune_cache();  // the journal holds every entry ever made; the run kept these
  if (state.cache.size() != cache_entries)
    return damaged(jpath, "holds " + std::to_string(state.cache.size()) + " cache entries, the checkpoint says " +
                              std::to_string(cache_entries));
  for (const std::string& g : state.population)
    if (!state.cache.find(g)) return damaged(jpath, "a genome of the population was never evaluated");
  out.state = std::move(state);
  return out;
}

// The process-wide handlers of btforge/io/interrupt.hpp, in graceful mode: the first signal sets the flag
// the loops poll, a second one ends the process (exit 130) at once.
void install_stop_signal_handlers() {
  io::install_interrupt_handlers();
  io::set_graceful_stop(true);
}

bool stop_requested() { return io::stop_requested(); }

void clear_stop_request() { io::clear_stop_request(); }

}  // namespace btforge::ga
