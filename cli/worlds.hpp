#pragma once
// The worlds a tree can run in, by name, for run / evolve / compare.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "sim/episode.hpp"

namespace btforge::cli {

// "symbolic" always; "physics" when built with Simbody.
std::vector<std::string> world_names();

using WorldFactory = std::function<std::unique_ptr<sim::EpisodeWorld>()>;

// A factory for the named world with these disturbances, or nullptr after printing why (an
// unknown name, a disturbance the world cannot apply, a physics: section error or an init
// literal that does not hold in the scene). Each call of the factory builds an independent world.
WorldFactory world_factory(const LoadedDomain& loaded, const std::string& name, const model::Disturbances& disturbances);

}  // namespace btforge::cli
