#pragma once
// The MPI evaluator's messages (btforge/ga/mpi/mpi_evaluator.hpp), without MPI: rank 0 sends a unit of
// work as text, a worker answers with its samples in binary. Both directions are here so that
// they are tested against each other without mpirun (tests/mpi/wire_test.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "btforge/bt/vocabulary.hpp"
#include "btforge/ga/evaluation.hpp"

namespace btforge::ga::mpi {

enum Tag : int { kWork = 1, kResult = 2, kStop = 3, kBye = 4, kError = 5 };

// One episode of one task of a batch.
struct Job {
  std::size_t task;
  std::uint32_t k;
};

// Jobs [first, first + count) of `jobs` as a unit: "u ID SEED MAX_TICKS W1..W6 D C\n" (cost weights
// and the distance weight in hexadecimal floating point, C 1 for common draws, exact both ways) then one "FIRST_EPISODE
// COUNT GENOME\n" per run of jobs of the same genome.
std::string encode_unit(std::uint64_t id, const EvaluationBatch& batch, const EpisodeSettings& settings,
                        const std::vector<Job>& jobs, std::size_t first, std::size_t count);
// The unit back, its genomes parsed with `vocabulary`. "" on success, else what is wrong.
std::string decode_unit(const std::string& text, const bt::Vocabulary& vocabulary, std::uint64_t& id,
                        EvaluationBatch& batch, EpisodeSettings& settings);

// A worker's answer: the unit's id, the sample count, then per sample cost (f64), outcome (u32),
// goal reached (u32), ticks (u64), in the machine's byte order (every rank runs this build).
std::string encode_results(std::uint64_t id, const std::vector<std::vector<EpisodeSample>>& results);
// The id of an answer; false when it is too short to hold one.
bool decode_result_id(const char* data, std::size_t bytes, std::uint64_t& id);
// The samples of an answer that must hold exactly `expected` of them; false otherwise.
bool decode_results(const char* data, std::size_t bytes, std::size_t expected, std::vector<EpisodeSample>& samples);

// Whether two settings evaluate alike (a worker keeps its evaluator while they do).
bool same_settings(const EpisodeSettings& a, const EpisodeSettings& b);

}  // namespace btforge::ga::mpi
