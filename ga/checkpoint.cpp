#include "ga/checkpoint.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include "io/atomic_file.hpp"

namespace btforge::ga {

double RunState::cost_of(const std::string& genome) const {
  const CostStats* s = cache.find(genome);
  return s ? s->mean() : std::numeric_limits<double>::infinity();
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
constexpr int kVersion = 1;

nlohmann::json row_json(const GenerationStats& g) {
  return nlohmann::json{{"generation", g.generation}, {"best", g.best}, {"median", g.median}, {"mean", g.mean},
                        {"evaluations", g.evaluations}, {"cache_hits", g.cache_hits}, {"episodes", g.episodes},
                        {"wall_seconds", g.wall_seconds}, {"best_genome", g.best_genome}};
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
      {"world", s.world ? world_json(*s.world) : nlohmann::json(nullptr)},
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
      {"journal", {{"file", kJournalFile}, {"bytes", s.journal_bytes}, {"rows", s.journaled_rows},
                   {"cache_entries", s.cache.size()}}},
  };
}

RunState run_state_from_json(const nlohmann::json& j) {
  if (j.at("format").get<std::string>() != kFormat) throw std::runtime_error("not a btforge GA checkpoint");
  if (j.at("version").get<int>() != kVersion)
    throw std::runtime_error("checkpoint version " + std::to_string(j.at("version").get<int>()) + " is not " +
                             std::to_string(kVersion));
  RunState s;
  s.config = config_from_json(j.at("config"));
  s.deterministic = j.at("deterministic").get<bool>();
  s.vocabulary_hash = j.at("vocabulary_hash").get<std::uint64_t>();
  // Absent in checkpoints written before the world was recorded: they still load.
  if (j.contains("world") && !j.at("world").is_null()) s.world = world_from_json(j.at("world"));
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
  return s;
}

namespace {

std::string journal_path(const std::string& dir) { return (std::filesystem::path(dir) / kJournalFile).string(); }

// Appends `lines` at `offset` (dropping whatever lies beyond it). Empty string on success.
std::string append_journal(const std::string& path, std::uint64_t offset, const std::string& lines, bool sync) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return "cannot open " + path + ": " + std::strerror(errno);
  auto fail = [&](const char* what) {
    const std::string reason = std::string("cannot ") + what + " " + path + ": " + std::strerror(errno);
    ::close(fd);
    return reason;
  };
  if (::ftruncate(fd, static_cast<off_t>(offset)) != 0) return fail("truncate");
  if (::lseek(fd, static_cast<off_t>(offset), SEEK_SET) < 0) return fail("seek in");
  std::size_t done = 0;
  while (done < lines.size()) {
    const ssize_t n = ::write(fd, lines.data() + done, lines.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (sync && ::fsync(fd) != 0) return fail("flush");
  if (::close(fd) != 0) return "cannot close " + path + ": " + std::strerror(errno);
  return {};
}

}  // namespace

std::string save_checkpoint(const std::string& dir, RunState& state, bool sync) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create directory " + dir + ": " + ec.message();
  std::string lines;
  for (const std::string& genome : state.cache.take_changes()) {
    nlohmann::json e = to_json(*state.cache.find(genome));
    e["genome"] = genome;
    lines += nlohmann::json{{"cache", std::move(e)}}.dump();
    lines += '\n';
  }
  for (std::size_t k = state.journaled_rows; k < state.history.size(); ++k) {
    lines += nlohmann::json{{"generation", row_json(state.history[k])}}.dump();
    lines += '\n';
  }
  if (std::string e = append_journal(journal_path(dir), state.journal_bytes, lines, sync); !e.empty()) return e;
  state.journal_bytes += lines.size();
  state.journaled_rows = state.history.size();
  return io::write_file_atomically((std::filesystem::path(dir) / kCheckpointFile).string(), to_json(state).dump(),
                                   sync ? io::Durability::Machine : io::Durability::Process);
}

CheckpointLoad load_checkpoint(const std::string& dir) {
  CheckpointLoad out;
  const std::string path = (std::filesystem::path(dir) / kCheckpointFile).string();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.error = "cannot read " + path + ": no checkpoint there";
    return out;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  RunState state;
  try {
    state = run_state_from_json(nlohmann::json::parse(buffer.str()));
  } catch (const std::exception& e) {
    out.error = path + ": not a valid checkpoint: " + e.what();
    return out;
  }
  const std::string jpath = journal_path(dir);
  std::ifstream journal(jpath, std::ios::binary);
  std::string text(static_cast<std::size_t>(state.journal_bytes), '\0');
  if (!journal || !journal.read(text.data(), static_cast<std::streamsize>(text.size()))) {
    out.error = jpath + ": shorter than the " + std::to_string(state.journal_bytes) + " bytes the checkpoint commits";
    return out;
  }
  std::size_t line_no = 0;
  try {
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      if (end == std::string::npos) throw std::runtime_error("unterminated last line");
      ++line_no;
      const auto j = nlohmann::json::parse(text.begin() + static_cast<std::ptrdiff_t>(start),
                                           text.begin() + static_cast<std::ptrdiff_t>(end));
      if (j.contains("cache")) {
        const auto& e = j.at("cache");
        state.cache.restore(e.at("genome").get<std::string>(), cost_stats_from_json(e));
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
  out.state = std::move(state);
  return out;
}

namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }
}  // namespace

void install_stop_signal_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal takes the default action
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop != 0; }

void clear_stop_request() { g_stop = 0; }

}  // namespace btforge::ga
