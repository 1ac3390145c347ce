// Rank 0 of `btforge evolve --mpi`: MpiEvaluator hands units of episodes to the worker ranks and
// collects their samples (messages: btforge/ga/mpi/wire.hpp; the workers' loop: btforge/ga/mpi/worker.cpp).
#include "btforge/ga/mpi/mpi_evaluator.hpp"

#include <algorithm>
#include <sstream>
#include <thread>

#include "btforge/bt/ids.hpp"
#include "btforge/ga/mpi/wire.hpp"

namespace btforge::ga::mpi {
namespace {

// Two units in flight per worker: the next one is already there when the current one is done,
// which hides rank 0's polling latency.
constexpr std::size_t kInFlight = 2;

std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) return "MPI error " + std::to_string(code);
  return std::string(text, static_cast<std::size_t>(length));
}

// The position in workers_ of an MPI rank (worker w is rank w + 1, rank 0 is this one), or -1 for
// a rank that is not one of the workers.
int worker_of_rank(int rank, std::size_t workers) {
  return rank >= 1 && static_cast<std::size_t>(rank) <= workers ? rank - 1 : -1;
}

}  // namespace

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
    options_.log("rank " + std::to_string(w.rank) + " " + why + "; " + std::to_string(resent) +
                 " unit(s) re-sent to the other " + std::to_string(live_workers()) + " worker rank(s)");
}

bool MpiEvaluator::send_unit(Worker& w, const std::string& text) {
  Send s;
  s.buffer = std::make_shared<std::string>(text);
  const int rc =
      MPI_Isend(s.buffer->data(), static_cast<int>(s.buffer->size()), MPI_CHAR, w.rank, kWork, comm_, &s.request);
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

std::vector<std::vector<EpisodeSample>> MpiEvaluator::evaluate(const EvaluationBatch& batch,
                                                               const std::function<bool()>& cancel) {
  failure_.clear();
  std::vector<Job> jobs;
  std::vector<std::vector<EpisodeSample>> out(batch.tasks.size());
  for (std::size_t t = 0; t < batch.tasks.size(); ++t) {
    out[t].resize(batch.tasks[t].episodes);
    for (std::uint32_t k = 0; k < batch.tasks[t].episodes; ++k) jobs.push_back({t, k});
  }
  const auto no_worker = [&] {
    failure_ = workers_.empty()
                   ? "no worker rank: run with mpirun -np K, K >= 2"
                   : "no worker rank is left (lost: every one of the " + std::to_string(workers_.size()) + ")";
    return std::vector<std::vector<EpisodeSample>>{};
  };
  if (live_workers() == 0) return no_worker();

  // At least four units per worker so a slow episode does not hold up the batch, at most
  // max_unit_jobs episodes each.
  const std::size_t live = static_cast<std::size_t>(live_workers());
  const std::size_t chunk = std::clamp<std::size_t>((jobs.size() + 4 * live - 1) / (4 * live), 1,
                                                    std::max<std::uint32_t>(1, options_.max_unit_jobs));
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
  std::vector<EpisodeSample> samples;
  while (remaining > 0) {
    if (cancel && cancel()) return {};
    const auto now = Clock::now();
    for (Worker& w : workers_) {
      while (!w.lost && w.in_flight.size() < kInFlight && !queue.empty()) {
        const std::size_t u = queue.front();
        queue.pop_front();
        if (units_[u].done) continue;
        if (!send_unit(w, encode_unit(units_[u].id, batch, settings_, jobs, units_[u].first_job, units_[u].jobs))) {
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
      if (const int rc =
              MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, comm_, MPI_STATUS_IGNORE);
          rc != MPI_SUCCESS) {
        failure_ = "MPI_Recv failed: " + mpi_error_text(rc);
        return {};
      }
      const int from = worker_of_rank(status.MPI_SOURCE, workers_.size());
      Worker* w = from >= 0 ? &workers_[bt::to_index(from)] : nullptr;
      std::uint64_t id = 0;
      if (w && status.MPI_TAG == kResult && decode_result_id(message.data(), static_cast<std::size_t>(bytes), id)) {
        if (id >= first_id && id < first_id + units_.size()) {
          const std::size_t u = static_cast<std::size_t>(id - first_id);
          Unit& unit = units_[u];
          if (auto it = std::find(w->in_flight.begin(), w->in_flight.end(), u); it != w->in_flight.end()) {
            w->in_flight.erase(it);
            w->waiting_since = Clock::now();
          }
          // Any rank's answer will do (episodes are deterministic given their seed), also a
          // late one from a rank given up on.
          if (!unit.done && decode_results(message.data(), static_cast<std::size_t>(bytes), unit.jobs, samples)) {
            for (std::size_t i = 0; i < unit.jobs; ++i) {
              const Job& job = jobs[unit.first_job + i];
              out[job.task][job.k] = samples[i];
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
    if (MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, comm_, MPI_STATUS_IGNORE) !=
        MPI_SUCCESS)
      break;
    // Results of a cancelled batch are dropped; a goodbye (or an error report) ends the wait.
    const int from = worker_of_rank(status.MPI_SOURCE, workers_.size());
    if ((status.MPI_TAG == kBye || status.MPI_TAG == kError) && from >= 0) waiting[bt::to_index(from)] = false;
  }
  for (MPI_Request& r : stops) {
    int done = 0;
    MPI_Test(&r, &done, MPI_STATUS_IGNORE);
    if (!done && r != MPI_REQUEST_NULL) MPI_Request_free(&r);
  }
  for (Worker& w : workers_) park(w);
  return std::find(waiting.begin(), waiting.end(), true) == waiting.end();
}

}  // namespace btforge::ga::mpi
