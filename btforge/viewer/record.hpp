#pragma once
// `btforge run --record FILE.html`: one recorded episode written as the viewer page. Keeps the
// command's part to a few calls:
//   auto record = viewer::RecordSession::open(path, grounded, world, "physics");  // error()?
//   record->attach(options, tree);            // status sink, first tree
//   run the episode in record->world()        // replanning: EpisodeOptions::on_tree = tree_observer()
//   record->write(result, seed);              // "" or why the file could not be written
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "btforge/viewer/page.hpp"
#include "btforge/viewer/recorder.hpp"

namespace btforge::viewer {

// FILE.html or FILE.htm (any case).
bool is_record_path(std::string_view path);

class RecordSession {
 public:
  // Loads three.js first when the world has a 3D scene, so a missing libjs-three is reported
  // before the episode runs (error() says which file and how to install it).
  static std::unique_ptr<RecordSession> open(std::string path, const model::Grounded& grounded,
                                             sim::EpisodeWorld& world, std::string world_name);
  const std::string& error() const { return error_; }

  // Chains the recorder's status sink in front of options.on_status_change and notes the tree.
  void attach(sim::EpisodeOptions& options, const bt::Tree& tree);
  sim::EpisodeWorld& world() { return recorder_.world(); }
  // For sim::EpisodeOptions::on_tree: observes the tree before each tick.
  std::function<void(std::uint64_t, const bt::Tree&)> tree_observer();
  // Writes the page atomically; "" on success, else the reason.
  std::string write(const sim::EpisodeResult& result, std::uint64_t seed);

  const EpisodeRecorder& recorder() const { return recorder_; }

 private:
  RecordSession(std::string path, const model::Grounded& grounded, sim::EpisodeWorld& world, std::string world_name);
  std::string path_, error_;
  EpisodeRecorder recorder_;
  std::optional<ThreeJs> three_;
};

}  // namespace btforge::viewer
