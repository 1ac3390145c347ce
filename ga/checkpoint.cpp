#include "ga/checkpoint.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace btforge::ga {

double RunState::cost_of(const std::string& genome) const {
  const CostStats* s = cache.find(genome);
  return s ? s->mean() : std::numeric_limits<double>::infinity();
}

namespace {

constexpr const char* kFormat = "btforge-ga-checkpoint";
constexpr int kVersion = 1;

nlohmann::json row_json(const GenerationStats& g) {
  return nlohmann::json{{"generation", g.generation}, {"best", g.best}, {"median", g.median}, {"mean", g.mean},
                        {"evaluations", g.evaluations}, {"cache_hits", g.cache_hits}, {"episodes", g.episodes},
                        {"wall_seconds", g.wall_seconds}, {"best_genome", g.best_genome}};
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
  nlohmann::json history = nlohmann::json::array();
  for (const auto& g : s.history) history.push_back(row_json(g));
  const auto& r = s.rng.state();
  return nlohmann::json{
      {"format", kFormat},
      {"version", kVersion},
      {"config", to_json(s.config)},
      {"deterministic", s.deterministic},
      {"vocabulary_hash", s.vocabulary_hash},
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
      {"history", std::move(history)},
      {"cache", s.cache.to_json()},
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
  for (const auto& g : j.at("history")) s.history.push_back(row_from_json(g));
  s.cache = EvaluationCache::from_json(j.at("cache"));
  return s;
}

std::string write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return "cannot create " + tmp + ": " + std::strerror(errno);
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = "cannot write " + tmp + ": " + std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return reason;
    }
    done += static_cast<std::size_t>(n);
  }
  // fsync before rename: otherwise a crash of the machine (not just the process) can leave the
  // new name pointing at an empty file.
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string reason = "cannot flush " + tmp + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return reason;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = "cannot rename " + tmp + " to " + path + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return reason;
  }
  return {};
}

std::string save_checkpoint(const std::string& dir, const RunState& state) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create directory " + dir + ": " + ec.message();
  return write_file_atomically((std::filesystem::path(dir) / kCheckpointFile).string(), to_json(state).dump());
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
  try {
    out.state = run_state_from_json(nlohmann::json::parse(buffer.str()));
  } catch (const std::exception& e) {
    out.error = path + ": not a valid checkpoint: " + e.what();
  }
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
