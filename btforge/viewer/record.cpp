#include "btforge/viewer/record.hpp"

#include <cctype>

#include "btforge/io/atomic_file.hpp"

namespace btforge::viewer {

bool is_record_path(std::string_view path) {
  std::string lower(path);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto ends_with = [&lower](std::string_view tail) {
    return lower.size() > tail.size() && lower.compare(lower.size() - tail.size(), tail.size(), tail) == 0;
  };
  return ends_with(".html") || ends_with(".htm");
}

RecordSession::RecordSession(std::string path, const model::Grounded& grounded, sim::EpisodeWorld& world,
                             std::string world_name)
    : path_(std::move(path)), recorder_(grounded, world, std::move(world_name)) {}

std::unique_ptr<RecordSession> RecordSession::open(std::string path, const model::Grounded& grounded,
                                                   sim::EpisodeWorld& world, std::string world_name) {
  std::unique_ptr<RecordSession> session(new RecordSession(std::move(path), grounded, world, std::move(world_name)));
  if (session->recorder_.recording().scene) {
    ThreeJsLoad load = load_three_js();
    if (!load.js) session->error_ = "--record: " + load.error;
    session->three_ = std::move(load.js);
  }
  return session;
}

void RecordSession::attach(sim::EpisodeOptions& options, const bt::Tree& tree) {
  options.on_status_change = recorder_.status_sink(std::move(options.on_status_change));
  recorder_.observe_tree(0, tree);
}

std::function<void(std::uint64_t, const bt::Tree&)> RecordSession::tree_observer() {
  return [this](std::uint64_t tick, const bt::Tree& tree) { recorder_.observe_tree(tick, tree); };
}

std::string RecordSession::write(const sim::EpisodeResult& result, std::uint64_t seed) {
  recorder_.finish(result, seed);
  return io::write_file_atomically(path_, episode_page(recorder_.recording(), three_ ? &*three_ : nullptr));
}

}  // namespace btforge::viewer
