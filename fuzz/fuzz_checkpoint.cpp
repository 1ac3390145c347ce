// libFuzzer target: GA run files (btforge/ga/checkpoint.hpp), the input cut into checkpoint.json and
// run.journal (fuzz/split.hpp) and written to a directory of this process. load_checkpoint never
// throws; it loads a state or says why not ("checkpoint damaged: FILE: why" and the like). Each
// input is loaded twice: as given (the checksums must catch most changes) and resealed, its
// checksum and journal.hash/bytes recomputed as btforge would write them, so the fuzzer reaches
// the checks behind the checksums. A loaded state is one the GA can resume (generation and
// population as the config says, every genome of the population evaluated), and saving it again
// and loading that gives the same state.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fuzz/split.hpp"
#include "fuzz/require.hpp"
#include "btforge/ga/checkpoint.hpp"
#include "btforge/ga/state.hpp"
#include "btforge/sim/seed.hpp"

namespace {

using namespace btforge;

// A char array, not a std::string: the exit handler runs after static strings are destroyed.
char run_dir_path[] = "/tmp/btforge-fuzz-checkpoint-XXXXXX";

const std::string& run_dir() {
  static const std::string dir = [] {
    if (!mkdtemp(run_dir_path)) {
      std::perror("fuzz: mkdtemp");
      std::abort();
    }
    // Left behind only when the process dies (a finding); removed at a normal exit.
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(run_dir_path, ec);
    });
    return std::string(run_dir_path);
  }();
  return dir;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  fuzz::require(static_cast<bool>(out), "the fuzz directory is writable");
}

std::string hex64(std::uint64_t h) {
  static const char kHex[] = "0123456789abcdef";
  std::string out(16, '0');
  for (std::size_t k = 16; k-- > 0; h >>= 4) out[k] = kHex[h & 15];
  return out;
}

// btforge/ga/checkpoint.cpp's journal hash: every committed line folded into the previous value.
std::uint64_t journal_hash(const std::string& journal) {
  std::uint64_t hash = ga::kJournalHashStart;
  std::size_t start = 0;
  while (start < journal.size()) {
    const std::size_t end = journal.find('\n', start);
    if (end == std::string::npos) break;
    hash = sim::stable_hash(hex64(hash) + journal.substr(start, end - start));
    start = end + 1;
  }
  return hash;
}

// The checkpoint with the checksums of a file btforge wrote, or "" when it is no JSON object.
std::string reseal(const std::string& checkpoint, const std::string& journal) {
  nlohmann::json body = nlohmann::json::parse(checkpoint, nullptr, /*allow_exceptions=*/false);
  if (!body.is_object()) return {};
  body.erase("checksum");
  // Committed up to the last complete line: what follows is what a killed save leaves.
  const std::size_t last = journal.rfind('\n');
  const std::size_t committed = last == std::string::npos ? 0 : last + 1;
  if (body.contains("journal") && body["journal"].is_object()) {
    body["journal"]["bytes"] = committed;
    body["journal"]["hash"] = hex64(journal_hash(journal.substr(0, committed)));
  }
  return ga::checkpoint_file_text(body);
}

void check_loaded(const ga::CheckpointLoad& load) {
  if (!load.state) {
    fuzz::require(!load.error.empty(), "a refused checkpoint says why");
    return;
  }
  fuzz::require(load.error.empty(), "a loaded checkpoint has no error");
  const ga::RunState& s = *load.state;
  fuzz::require(s.generation >= 0 && s.generation < s.config.generations, "the generation is in range");
  fuzz::require(s.population.size() == static_cast<std::size_t>(s.config.population()),
                "the population is as large as the config says");
  fuzz::require(s.history.size() == s.journaled_rows, "one history row per journaled row");
  for (const auto& g : s.population) fuzz::require(s.cache.find(g) != nullptr, "the population was evaluated");
}

void load_save_load(const std::string& dir) {
  ga::CheckpointLoad first = ga::load_checkpoint(dir);
  check_loaded(first);
  if (!first.state) return;
  ga::RunState state = std::move(*first.state);
  const std::string saved = ga::save_checkpoint(dir, state, /*sync=*/false);
  fuzz::require(saved.empty(), "a loaded checkpoint saves again");
  ga::CheckpointLoad second = ga::load_checkpoint(dir);
  if (!second.state) std::fprintf(stderr, "fuzz: %s\n", second.error.c_str());
  fuzz::require(second.state.has_value(), "a checkpoint saved from a loaded one loads");
  check_loaded(second);
  fuzz::require(ga::to_json(*second.state).dump() == ga::to_json(state).dump(), "saving and loading keeps the state");
  fuzz::require(second.state->history.size() == state.history.size(), "saving and loading keeps the history");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto [checkpoint, journal] = fuzz::split_input(input, "\n--journal--\n");
  const std::string& dir = run_dir();
  const std::string checkpoint_path = dir + "/" + ga::kCheckpointFile;
  const std::string journal_path = dir + "/" + ga::kJournalFile;

  write_file(checkpoint_path, checkpoint);
  write_file(journal_path, journal);
  load_save_load(dir);

  const std::string sealed = reseal(checkpoint, journal);
  if (sealed.empty()) return 0;
  write_file(checkpoint_path, sealed);
  write_file(journal_path, journal);
  load_save_load(dir);
  return 0;
}
