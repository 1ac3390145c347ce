#include "btforge/ga/mpi/wire.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "btforge/bt/genome.hpp"

namespace btforge::ga::mpi {
namespace {

constexpr std::size_t kHeaderBytes = 2 * sizeof(std::uint64_t);
constexpr std::size_t kSampleBytes = 2 * sizeof(double) + 2 * sizeof(std::uint32_t) + sizeof(std::uint64_t);

std::string hex(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}

template <typename T>
void put(std::string& out, T x) {
  out.append(reinterpret_cast<const char*>(&x), sizeof x);
}
template <typename T>
T get(const char*& p) {
  T x;
  std::memcpy(&x, p, sizeof x);
  p += sizeof x;
  return x;
}

}  // namespace

std::string encode_unit(std::uint64_t id, const EvaluationBatch& batch, const EpisodeSettings& s,
                        const std::vector<Job>& jobs, std::size_t first, std::size_t count) {
  const model::CostWeights& w = s.weights;
  std::string out = "u " + std::to_string(id) + ' ' + std::to_string(batch.run_seed) + ' ' +
                    std::to_string(s.max_ticks) + ' ' + sim::to_string(s.until) + ' ' + hex(w.per_millimetre) + ' ' +
                    hex(w.per_node) + ' ' + hex(w.per_unmet_goal) + ' ' + hex(w.failure) + ' ' + hex(w.timeout) + ' ' +
                    hex(w.per_tick) + ' ' + hex(s.distance_weight) + ' ' + hex(s.pose_weight) + ' ' +
                    (!batch.common_draws ? "0"
                     : batch.run_seeds   ? "2"
                                         : "1") +
                    '\n';
  std::size_t j = first;
  while (j < first + count) {
    std::size_t end = j;
    while (end < first + count && jobs[end].task == jobs[j].task) ++end;
    const EvaluationTask& task = batch.tasks[jobs[j].task];
    out += std::to_string(task.first_episode + jobs[j].k) + ' ' + std::to_string(end - j) + ' ' + task.genome + '\n';
    j = end;
  }
  return out;
}

std::string decode_unit(const std::string& text, const bt::Vocabulary& vocabulary, std::uint64_t& id,
                        EvaluationBatch& batch, EpisodeSettings& settings) {
  std::istringstream in(text);
  std::string line, word;
  if (!std::getline(in, line)) return "empty unit";
  {
    std::istringstream head(line);
    std::string w[8], until;
    int draws = 0;  // 0: a stream per genome, 1: common draws, 2: common draws seeded as `btforge run` seeds
    head >> word >> id >> batch.run_seed >> settings.max_ticks >> until >> w[0] >> w[1] >> w[2] >> w[3] >> w[4] >>
        w[5] >> w[6] >> w[7] >> draws;
    batch.common_draws = draws != 0;
    batch.run_seeds = draws == 2;
    if (!head || draws < 0 || draws > 2 || word != "u" || !sim::parse_until(until, settings.until))
      return "bad unit header '" + line + "'";
    model::CostWeights& c = settings.weights;
    double* fields[6] = {&c.per_millimetre, &c.per_node, &c.per_unmet_goal, &c.failure, &c.timeout, &c.per_tick};
    for (int i = 0; i < 6; ++i) *fields[i] = std::strtod(w[i].c_str(), nullptr);
    settings.distance_weight = std::strtod(w[6].c_str(), nullptr);
    settings.pose_weight = std::strtod(w[7].c_str(), nullptr);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream row(line);
    EvaluationTask task;
    row >> task.first_episode >> task.episodes;
    std::getline(row, task.genome);
    if (!row && !row.eof()) return "bad unit line '" + line + "'";
    if (!task.genome.empty() && task.genome.front() == ' ') task.genome.erase(0, 1);
    bt::GenomeParse parsed = bt::parse_genome(task.genome, vocabulary);
    if (!parsed.ok()) return "genome '" + task.genome + "': " + parsed.errors.front().message;
    task.tree = std::move(parsed.tree);
    batch.tasks.push_back(std::move(task));
  }
  return {};
}

std::string encode_results(std::uint64_t id, const std::vector<std::vector<EpisodeSample>>& results) {
  std::string reply;
  std::uint64_t n = 0;
  for (const auto& r : results) n += r.size();
  reply.reserve(kHeaderBytes + n * kSampleBytes);
  put<std::uint64_t>(reply, id);
  put<std::uint64_t>(reply, n);
  for (const auto& r : results)
    for (const EpisodeSample& s : r) {
      put<double>(reply, s.cost);
      put<double>(reply, s.run_cost);
      put<std::uint32_t>(reply, static_cast<std::uint32_t>(s.outcome));
      put<std::uint32_t>(reply, s.goal_reached ? 1 : 0);
      put<std::uint64_t>(reply, s.ticks);
    }
  return reply;
}

bool decode_result_id(const char* data, std::size_t bytes, std::uint64_t& id) {
  if (bytes < kHeaderBytes) return false;
  id = get<std::uint64_t>(data);
  return true;
}

bool decode_results(const char* data, std::size_t bytes, std::size_t expected, std::vector<EpisodeSample>& samples) {
  if (bytes != kHeaderBytes + expected * kSampleBytes) return false;
  const char* p = data + sizeof(std::uint64_t);
  if (get<std::uint64_t>(p) != expected) return false;
  samples.resize(expected);
  for (EpisodeSample& s : samples) {
    s.cost = get<double>(p);
    s.run_cost = get<double>(p);
    s.outcome = static_cast<sim::Outcome>(get<std::uint32_t>(p));
    s.goal_reached = get<std::uint32_t>(p) != 0;
    s.ticks = get<std::uint64_t>(p);
  }
  return true;
}

bool same_settings(const EpisodeSettings& a, const EpisodeSettings& b) {
  const model::CostWeights &x = a.weights, &y = b.weights;
  return a.max_ticks == b.max_ticks && a.until == b.until && a.distance_weight == b.distance_weight &&
         a.pose_weight == b.pose_weight && x.per_millimetre == y.per_millimetre && x.per_node == y.per_node &&
         x.per_unmet_goal == y.per_unmet_goal && x.failure == y.failure && x.timeout == y.timeout &&
         x.per_tick == y.per_tick;
}

}  // namespace btforge::ga::mpi
