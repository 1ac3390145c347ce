// make_body_probe() of a build without the physics world: no world has bodies.
#include "btforge/viewer/recorder.hpp"

namespace btforge::viewer {

std::unique_ptr<BodyProbe> make_body_probe(sim::EpisodeWorld&) { return nullptr; }

}  // namespace btforge::viewer
