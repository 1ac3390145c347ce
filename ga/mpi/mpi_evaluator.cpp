#include "ga/mpi/mpi_evaluator.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>
#include <unordered_map>

#include "bt/genome.hpp"

namespace btforge::ga::mpi {
namespace {

enum Tag : int { kWork = 1, kResult = 2, kStop = 3, kBye = 4, kError = 5 };

// Two units in flight per worker: the next one is already there when the current one is done,
// which hides rank 0's polling latency.
constexpr std::size_t kInFlight = 2;
constexpr std::size_t kSampleBytes = sizeof(double) + 2 * sizeof(std::uint32_t) + sizeof(std::uint64_t);

std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) return "MPI error " + std::to_string(code);
  return std::string(text, static_cast<std::size_t>(length));
}

// Hexadecimal floating point: exact in both directions.
std::string hex(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}

void put_u64(std::string& out, std::uint64_t x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); }
void put_u32(std::string& out, std::uint32_t x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); }
void put_f64(std::string& out, double x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); }
template <typename T>
T get(const char*& p) {
  T x;
  std::memcpy(&x, p, sizeof x);
  p += sizeof x;
  return x;
}

struct Job {
  std::size_t task;
  std::uint32_t k;
};

// "u ID SEED MAX_TICKS W1..W6\n" then one "FIRST_EPISODE COUNT GENOME\n" per run of jobs of the
// same genome.
std::string unit_text(std::uint64_t id, const EvaluationBatch& batch, const EpisodeSettings& s, const std::vector<Job>& jobs,
                      std::size_t first, std::size_t count) {
  const model::CostWeights& w = s.weights;
  std::string out = "u " + std::to_string(id) + ' ' + std::to_string(batch.run_seed) + ' ' + std::to_string(s.max_ticks) + ' ' +
                    hex(w.per_millimetre) + ' ' + hex(w.per_node) + ' ' + hex(w.per_unmet_goal) + ' ' + hex(w.failure) + ' ' +
                    hex(w.timeout) + ' ' + hex(w.per_tick) + '\n';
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

bool same(const EpisodeSettings& a, const EpisodeSettings& b) {
  const model::CostWeights &x = a.weights, &y = b.weights;
  return a.max_ticks == b.max_ticks && x.per_millimetre == y.per_millimetre && x.per_node == y.per_node &&
         x.per_unmet_goal == y.per_unmet_goal && x.failure == y.failure && x.timeout == y.timeout && x.per_tick == y.per_tick;
}

}  // namespace

// ---- rank 0

std::vector<std::shared_ptr<std::string>>& MpiEvaluator::parked() {
  static auto* buffers = new std::vector<std::shared_ptr<std::string>>();  // never freed on purpose
  return *buffers;
}

MpiEvaluator::MpiEvaluator(MPI_Comm comm, MpiOptions options) : comm_(comm), options_(std::move(options)) {
  MPI_Comm_set_errhandler(comm_, MPI_ERRORS_RETURN);
  int size = 1;
  MPI_Comm_size(comm_, &size);
  for (int r = 1; r < size; ++r) {
    Worker w;
    w.rank = r;
    workers_.push_back(std::move(w));
  }
}

MpiEvaluator::~MpiEvaluator() { shutdown(); }

int MpiEvaluator::live_workers() const {
  return static_cast<int>(std::count_if(workers_.begin(), workers_.end(), [](const Worker& w) { return !w.lost; }));
}

std::vector<int> MpiEvaluator::lost_ranks() const {
  std::vector<int> out;
  for (const Worker& w : workers_)
    if (w.lost) out.push_back(w.rank);
  return out;
}

void MpiEvaluator::park(Worker& w) {
  for (Send& s : w.sends) {
    if (s.request != MPI_REQUEST_NULL) MPI_Request_free(&s.request);
    if (s.buffer) parked().push_back(std::move(s.buffer));
  }
  w.sends.clear();
}

void MpiEvaluator::lose(Worker& w, const std::string& why, std::deque<std::size_t>& queue) {
  if (w.lost) return;
  w.lost = true;
  std::size_t resent = 0;
  for (auto it = w.in_flight.rbegin(); it != w.in_flight.rend(); ++it)
    if (!units_[*it].done) {
      queue.push_front(*it);
      ++resent;
    }
  w.in_flight.clear();
  park(w);
  if (options_.log)
    options_.log("rank " + std::to_string(w.rank) + " " + why + "; " + std::to_string(resent) + " unit(s) re-sent to the other " +
                 std::to_string(live_workers()) + " worker rank(s)");
}

bool MpiEvaluator::send_unit(Worker& w, const std::string& text) {
  Send s;
  s.buffer = std::make_shared<std::string>(text);
  const int rc = MPI_Isend(s.buffer->data(), static_cast<int>(s.buffer->size()), MPI_CHAR, w.rank, kWork, comm_, &s.request);
  if (rc != MPI_SUCCESS) return false;
  w.sends.push_back(std::move(s));
  return true;
}

void MpiEvaluator::reap_sends(Worker& w, std::deque<std::size_t>& queue) {
  for (auto it = w.sends.begin(); it != w.sends.end();) {
    int done = 0;
    const int rc = MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    if (rc != MPI_SUCCESS) {
      lose(w, "cannot be reached (" + mpi_error_text(rc) + ")", queue);
      return;
    }
    it = done ? w.sends.erase(it) : std::next(it);
  }
}

std::vector<std::vector<EpisodeSample>> MpiEvaluator::evaluate(const EvaluationBatch& batch, const std::function<bool()>& cancel) {
  failure_.clear();
  std::vector<Job> jobs;
  std::vector<std::vector<EpisodeSample>> out(batch.tasks.size());
  for (std::size_t t = 0; t < batch.tasks.size(); ++t) {
    out[t].resize(batch.tasks[t].episodes);
    for (std::uint32_t k = 0; k < batch.tasks[t].episodes; ++k) jobs.push_back({t, k});
  }
  const auto no_worker = [&] {
    failure_ = workers_.empty() ? "no worker rank: run with mpirun -np K, K >= 2"
                                : "no worker rank is left (lost: every one of the " + std::to_string(workers_.size()) + ")";
    return std::vector<std::vector<EpisodeSample>>{};
  };
  if (live_workers() == 0) return no_worker();

  // At least four units per worker so a slow episode does not hold up the batch, at most
  // max_unit_jobs episodes each.
  const std::size_t live = static_cast<std::size_t>(live_workers());
  const std::size_t chunk =
      std::clamp<std::size_t>((jobs.size() + 4 * live - 1) / (4 * live), 1, std::max<std::uint32_t>(1, options_.max_unit_jobs));
  units_.clear();
  const std::uint64_t first_id = next_unit_id_;
  std::deque<std::size_t> queue;
  for (std::size_t j = 0; j < jobs.size(); j += chunk) {
    queue.push_back(units_.size());
    units_.push_back(Unit{next_unit_id_++, j, std::min(chunk, jobs.size() - j), false});
  }
  std::size_t remaining = units_.size();
  for (Worker& w : workers_) w.in_flight.clear();  // stale units of a cancelled batch are ignored

  const auto timeout = std::chrono::duration<double>(options_.timeout_seconds);
  auto idle = std::chrono::microseconds(20);
  std::vector<char> message;
  while (remaining > 0) {
    if (cancel && cancel()) return {};
    const auto now = Clock::now();
    for (Worker& w : workers_) {
      while (!w.lost && w.in_flight.size() < kInFlight && !queue.empty()) {
        const std::size_t u = queue.front();
        queue.pop_front();
        if (units_[u].done) continue;
        if (!send_unit(w, unit_text(units_[u].id, batch, settings_, jobs, units_[u].first_job, units_[u].jobs))) {
          queue.push_front(u);
          lose(w, "cannot be sent work", queue);
          break;
        }
        if (w.in_flight.empty()) w.waiting_since = now;
        w.in_flight.push_back(u);
      }
    }
    if (live_workers() == 0) return no_worker();

    int flag = 0;
    MPI_Status status;
    if (const int rc = MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm_, &flag, &status); rc != MPI_SUCCESS) {
      failure_ = "MPI_Iprobe failed: " + mpi_error_text(rc);
      return {};
    }
    if (flag) {
      idle = std::chrono::microseconds(20);
      int bytes = 0;
      MPI_Get_count(&status, MPI_CHAR, &bytes);
      message.resize(static_cast<std::size_t>(std::max(bytes, 1)));
      if (const int rc = MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, comm_, MPI_STATUS_IGNORE);
          rc != MPI_SUCCESS) {
        failure_ = "MPI_Recv failed: " + mpi_error_text(rc);
        return {};
      }
      Worker* w = status.MPI_SOURCE >= 1 && static_cast<std::size_t>(status.MPI_SOURCE) <= workers_.size()
                      ? &workers_[static_cast<std::size_t>(status.MPI_SOURCE - 1)]
                      : nullptr;
      if (w && status.MPI_TAG == kResult && static_cast<std::size_t>(bytes) >= 2 * sizeof(std::uint64_t)) {
        const char* p = message.data();
        const auto id = get<std::uint64_t>(p);
        const auto n = get<std::uint64_t>(p);
        if (id >= first_id && id < first_id + units_.size()) {
          const std::size_t u = static_cast<std::size_t>(id - first_id);
          Unit& unit = units_[u];
          if (auto it = std::find(w->in_flight.begin(), w->in_flight.end(), u); it != w->in_flight.end()) {
            w->in_flight.erase(it);
            w->waiting_since = Clock::now();
          }
          // Any rank's answer will do (episodes are deterministic given their seed), also a
          // late one from a rank given up on.
          if (!unit.done && n == unit.jobs && static_cast<std::size_t>(bytes) == 2 * sizeof(std::uint64_t) + n * kSampleBytes) {
            for (std::size_t i = 0; i < unit.jobs; ++i) {
              const Job& job = jobs[unit.first_job + i];
              EpisodeSample& s = out[job.task][job.k];
              s.cost = get<double>(p);
              s.outcome = static_cast<sim::Outcome>(get<std::uint32_t>(p));
              s.goal_reached = get<std::uint32_t>(p) != 0;
              s.ticks = get<std::uint64_t>(p);
            }
            unit.done = true;
            --remaining;
          }
        }
      } else if (w && status.MPI_TAG == kError) {
        lose(*w, "failed: " + std::string(message.data(), static_cast<std::size_t>(bytes)), queue);
      } else if (w && status.MPI_TAG == kBye) {
        lose(*w, "left the run", queue);
      }
    } else {
      std::this_thread::sleep_for(idle);
      idle = std::min<std::chrono::microseconds>(idle * 2, std::chrono::microseconds(1000));
    }

    const auto later = Clock::now();
    for (Worker& w : workers_) {
      if (w.lost) continue;
      reap_sends(w, queue);
      if (!w.lost && !w.in_flight.empty() && later - w.waiting_since > timeout) {
        std::ostringstream why;
        why << "did not answer within " << options_.timeout_seconds << " s";
        lose(w, why.str(), queue);
      }
    }
  }
  return out;
}

bool MpiEvaluator::shutdown() {
  if (shut_down_) return true;
  shut_down_ = true;
  // Every worker is told, also the lost ones: one that was only slow can still end cleanly.
  std::vector<bool> waiting(workers_.size(), false);
  std::vector<MPI_Request> stops;
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    MPI_Request r = MPI_REQUEST_NULL;
    if (MPI_Isend(nullptr, 0, MPI_CHAR, workers_[i].rank, kStop, comm_, &r) == MPI_SUCCESS) {
      stops.push_back(r);
      waiting[i] = true;
    }
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(options_.timeout_seconds);
  std::vector<char> message;
  while (std::find(waiting.begin(), waiting.end(), true) != waiting.end() && Clock::now() < deadline) {
    int flag = 0;
    MPI_Status status;
    if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm_, &flag, &status) != MPI_SUCCESS) break;
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    message.resize(static_cast<std::size_t>(std::max(bytes, 1)));
    if (MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, comm_, MPI_STATUS_IGNORE) != MPI_SUCCESS) break;
    // Results of a cancelled batch are dropped; a goodbye (or an error report) ends the wait.
    if ((status.MPI_TAG == kBye || status.MPI_TAG == kError) && status.MPI_SOURCE >= 1 &&
        static_cast<std::size_t>(status.MPI_SOURCE) <= workers_.size())
      waiting[static_cast<std::size_t>(status.MPI_SOURCE - 1)] = false;
  }
  for (MPI_Request& r : stops) {
    int done = 0;
    MPI_Test(&r, &done, MPI_STATUS_IGNORE);
    if (!done && r != MPI_REQUEST_NULL) MPI_Request_free(&r);
  }
  for (Worker& w : workers_) park(w);
  return std::find(waiting.begin(), waiting.end(), true) == waiting.end();
}

// ---- workers

WorkerFaults WorkerFaults::from_environment(int rank) {
  WorkerFaults f;
  const char* who = std::getenv("BTFORGE_MPI_TEST_SILENT_RANK");
  if (!who || std::atoi(who) != rank) return f;
  if (const char* n = std::getenv("BTFORGE_MPI_TEST_SILENT_AFTER")) f.silent_after_units = std::atol(n);
  if (const char* n = std::getenv("BTFORGE_MPI_TEST_EXIT_AFTER")) f.exit_after_units = std::atol(n);
  return f;
}

namespace {

// Empty on success, else what is wrong with the unit.
std::string parse_unit(const std::string& text, const bt::Vocabulary& vocabulary, std::uint64_t& id, EvaluationBatch& batch,
                       EpisodeSettings& settings) {
  std::istringstream in(text);
  std::string line, word;
  if (!std::getline(in, line)) return "empty unit";
  {
    std::istringstream head(line);
    std::string w[6];
    head >> word >> id >> batch.run_seed >> settings.max_ticks >> w[0] >> w[1] >> w[2] >> w[3] >> w[4] >> w[5];
    if (!head || word != "u") return "bad unit header '" + line + "'";
    model::CostWeights& c = settings.weights;
    double* fields[6] = {&c.per_millimetre, &c.per_node, &c.per_unmet_goal, &c.failure, &c.timeout, &c.per_tick};
    for (int i = 0; i < 6; ++i) *fields[i] = std::strtod(w[i].c_str(), nullptr);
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

}  // namespace

int run_worker(MPI_Comm comm, const bt::Vocabulary& vocabulary, WorldFactory factory, const WorkerFaults& faults) {
  MPI_Comm_set_errhandler(comm, MPI_ERRORS_RETURN);
  std::unique_ptr<LocalEvaluator> evaluator;
  EpisodeSettings current;
  long units = 0;
  std::string text;
  for (;;) {
    // Polled with a sleep, not MPI_Probe: Open MPI's blocking calls spin a core, which an idle
    // worker would take from the ranks that compute when ranks outnumber cores.
    MPI_Status status;
    int flag = 0;
    for (auto idle = std::chrono::microseconds(20); !flag;) {
      if (MPI_Iprobe(0, MPI_ANY_TAG, comm, &flag, &status) != MPI_SUCCESS) return 1;
      if (!flag) {
        std::this_thread::sleep_for(idle);
        idle = std::min<std::chrono::microseconds>(idle * 2, std::chrono::microseconds(1000));
      }
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    text.assign(static_cast<std::size_t>(bytes), '\0');
    if (MPI_Recv(text.data(), bytes, MPI_CHAR, 0, status.MPI_TAG, comm, MPI_STATUS_IGNORE) != MPI_SUCCESS) return 1;
    if (status.MPI_TAG == kStop) return MPI_Send(nullptr, 0, MPI_CHAR, 0, kBye, comm) == MPI_SUCCESS ? 0 : 1;
    if (status.MPI_TAG != kWork) continue;

    if (faults.exit_after_units >= 0 && units >= faults.exit_after_units) std::_Exit(3);  // a crash, as abrupt as it gets
    if (faults.silent_after_units >= 0 && units >= faults.silent_after_units) {
      ++units;
      continue;  // a hung rank: takes work, never answers
    }
    std::uint64_t id = 0;
    EvaluationBatch batch;
    EpisodeSettings settings;
    if (std::string error = parse_unit(text, vocabulary, id, batch, settings); !error.empty()) {
      MPI_Send(error.data(), static_cast<int>(error.size()), MPI_CHAR, 0, kError, comm);
      return 1;
    }
    if (!evaluator || !same(settings, current)) {
      // One thread: one rank per core is how the work spreads.
      evaluator = std::make_unique<LocalEvaluator>(factory, settings, 1);
      current = settings;
    }
    const auto results = evaluator->evaluate(batch, {});
    std::string reply;
    put_u64(reply, id);
    std::uint64_t n = 0;
    for (const auto& r : results) n += r.size();
    put_u64(reply, n);
    for (const auto& r : results)
      for (const EpisodeSample& s : r) {
        put_f64(reply, s.cost);
        put_u32(reply, static_cast<std::uint32_t>(s.outcome));
        put_u32(reply, s.goal_reached ? 1 : 0);
        put_u64(reply, s.ticks);
      }
    if (MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_CHAR, 0, kResult, comm) != MPI_SUCCESS) return 1;
    ++units;
  }
}

}  // namespace btforge::ga::mpi
