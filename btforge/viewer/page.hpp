#pragma once
// The viewer's HTML: one self-contained file that works offline, with no server. The page's own
// script and style (btforge/viewer/page/*.js, *.css) are compiled into the library; three.js, for the 3D
// view of physics episodes, is read at run time from Debian's libjs-three and embedded inline
// (nothing is fetched when the page is viewed; a <script src> to a file:// path is not used:
// headless Chromium rendered such a page blank).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"
#include "btforge/viewer/recording.hpp"

namespace btforge::viewer {

// Where Debian's libjs-three puts three.js (global THREE) and its OrbitControls; the
// environment variable BTFORGE_THREE_DIR names another directory with the same layout.
inline constexpr const char* kThreeDir = "/usr/share/javascript/three";
inline constexpr const char* kThreeFile = "three.min.js";
inline constexpr const char* kOrbitControlsFile = "examples/js/controls/OrbitControls.js";

struct ThreeJs {
  std::string three, orbit_controls;
};
struct ThreeJsLoad {
  std::optional<ThreeJs> js;
  std::string error;  // when js is empty: which file could not be read and how to get it
};
// Reads both files from BTFORGE_THREE_DIR, or kThreeDir when it is unset.
ThreeJsLoad load_three_js();

// The page's data (format in btforge/viewer/page.cpp). Poses are rounded to 0.01 mm and 1e-5 in the
// quaternion, and a body is stored only in the ticks it moved.
nlohmann::json recording_json(const Recording& recording);

// The episode page. `three` is needed when the recording has a scene (physics); the symbolic
// page has no 3D view and embeds no three.js.
std::string episode_page(const Recording& recording, const ThreeJs* three);
// A static page of a tree: collapsible (`collapse_depth` levels shown, the root is level 1),
// searchable by name.
std::string tree_page(const bt::Tree& tree, const bt::Vocabulary& vocabulary, const std::string& title,
                      int collapse_depth = 4);

// JSON inside <script>: "</" becomes "<\/" (the same string to a JSON parser), so no text in it
// can close the script element.
std::string script_safe(std::string text);

}  // namespace btforge::viewer
