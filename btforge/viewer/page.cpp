// The page's data, embedded as <script type="application/json" id="btforge-data">:
//   mode "episode" | "tree", title, domain, world, seed, outcome, reason, ticks, tick_seconds
//   trees        [{from_tick, nodes: [[kind, name, subtree size, parallel label], ...]}]  pre-order
//   changes      [[tick, version, node, status 0 idle 1 running 2 success 3 failure], ...]
//   literals     names; goal, initial_true: indices; true_literals [[tick, [indices]]] at the ticks
//                the set changed
//   events       [[tick, kind, text], ...]  kinds as viewer::to_string(Event::Kind)
//   paused       ticks in which the tree was not ticked (the world settled)
//   scene        physics only: {brick_size, table_height, bricks: names, brick_sizes: [[x, y, z]] one per
//                brick, spots: [{name, x, y, yaw}]}
//   initial      {bricks: [[x, y, z, qw, qx, qy, qz]], gripper: [x, y, z, yaw, grasped]}
//   frames       [[tick, [[brick, x, y, z, qw, qx, qy, qz], ...], gripper or null], ...] at the
//                ticks something moved, only the bodies that moved (metres)
// Sampling: one pose per body per tick, at the end of the tick (0.1 s); the page interpolates
// between ticks while it plays. A 200-tick episode of 12 bricks all moving every tick is about
// 0.2 MB of frames (tests/viewer/page_test.cpp bounds the whole file under 2 MB).
#include "btforge/viewer/page.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "btforge/bt/json.hpp"
#include "btforge/bt/world.hpp"
#include "btforge/viewer/page_assets.hpp"
#include "btforge/io/text.hpp"

namespace btforge::viewer {
namespace {

double rounded(double value, double step) { return std::round(value / step) * step; }

nlohmann::json pose_json(const Pose& p) {
  nlohmann::json j = nlohmann::json::array();
  for (int k = 0; k < 3; ++k) j.push_back(rounded(p[k], 1e-5));
  for (int k = 3; k < 7; ++k) j.push_back(rounded(p[k], 1e-5));
  return j;
}

nlohmann::json gripper_json(const GripperState& g) {
  return {rounded(g.position[0], 1e-5), rounded(g.position[1], 1e-5), rounded(g.position[2], 1e-5),
          rounded(g.yaw, 1e-4), g.grasped};
}

nlohmann::json tree_json(const bt::Tree& tree, const bt::Vocabulary& vocabulary) {
  nlohmann::json nodes = nlohmann::json::array();
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const bt::Node& n = tree[i];
    std::string label;
    if (n.kind == bt::NodeKind::Parallel) {
      const std::int32_t children = tree.child_count(static_cast<std::int32_t>(i));
      label = std::to_string(n.threshold == 0 ? children : n.threshold) + "/" + std::to_string(children);
    }
    nodes.push_back(
        {std::string(bt::json_type_name(n.kind)), bt::is_leaf(n.kind) ? vocabulary.name(n) : "", n.size, label});
  }
  return nodes;
}

std::string read_file(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream ss;
  ss << in.rdbuf();
  ok = ok && !in.bad();
  return ss.str();
}

// Only "</script" can end a script element early; "<\/script" means the same in JS strings and
// regular expressions.
std::string script_text_safe(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 2) {
    std::string next = text.substr(at + 2, 6);
    for (char& c : next) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (next == "script") text.insert(at + 1, "\\");
  }
  return text;
}

std::string page(const std::string& title, const nlohmann::json& data, const ThreeJs* three) {
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  for (char c : title) html += c == '<' ? "&lt;" : c == '&' ? "&amp;" : std::string(1, c);
  html += "</title>\n<meta name=\"generator\" content=\"btforge\">\n<style>\n";
  html += assets::kViewerCss;
  // Errors and warnings are collected from the first script on, for the page's self-check.
  html +=
      "</style>\n<script>\nwindow.btforgeErrors = [];\n"
      "window.addEventListener('error', function (e) { window.btforgeErrors.push(String(e.message) + ' at ' + "
      "(e.filename || '') + ':' + (e.lineno || 0)); });\n"
      "(function () { ['error', 'warn'].forEach(function (level) { var original = console[level];\n"
      "  console[level] = function () { window.btforgeErrors.push('console.' + level + ': ' + "
      "Array.prototype.join.call(arguments, ' ')); original.apply(console, arguments); }; }); })();\n"
      "</script>\n</head>\n<body>\n";
  html += R"html(<header><h1 id="title"></h1><span id="outcome" class="outcome"></span>
<div id="player"><button id="prev" title="previous tick (left arrow)">&#9664;&#9664;</button><button id="play" title="play / pause (space)">&#9654;</button><button id="next" title="next tick (right arrow)">&#9654;&#9654;</button>
<label>speed <select id="speed"><option value="0.25">0.25&times;</option><option value="0.5">0.5&times;</option><option value="1" selected>1&times;</option><option value="2">2&times;</option><option value="4">4&times;</option><option value="8">8&times;</option></select></label>
<input id="slider" type="range" min="0" max="0" value="0"><span id="ticklabel"></span><span id="paused-note"></span></div></header>
<main><div id="left"><div id="view3d" class="panel"></div>
<div id="literals" class="panel"><h2>Literals <span id="literal-count" class="legend"></span><label class="legend"><input id="only-true" type="checkbox"> only true</label><span class="legend">&#9733; goal</span></h2><div id="literal-list"></div></div></div>
<div id="tree-panel" class="panel"><h2>Tree <span id="tree-count" class="legend"></span><input id="search" type="text" placeholder="search by name (Enter: next)"><span id="search-count" class="legend"></span>
<button id="expand-all">expand all</button><button id="collapse-all">collapse</button><label class="legend"><input id="follow" type="checkbox" checked> follow the running action</label></h2>
<div id="tree"></div><div id="details"></div></div></main>
<div id="timeline-panel" class="panel"><h2>Timeline <span id="event-count" class="legend"></span><span class="legend">click an event or the bar to jump to its tick</span></h2><div id="bar"><div id="cursor"></div></div><div id="events"></div></div>
)html";
  html += "<script type=\"application/json\" id=\"btforge-data\">";
  html += script_safe(io::dump_json(data));
  html += "</script>\n";
  if (three != nullptr) {
    html += "<script>\n" + script_text_safe(three->three) + "\n</script>\n";
    html += "<script>\n" + script_text_safe(three->orbit_controls) + "\n</script>\n";
    html += "<script>\n";
    html += assets::kScene3dJs;
    html += "\n</script>\n";
  }
  html += "<script>\n";
  html += assets::kViewerJs;
  html += "\n</script>\n";
  // When the viewer's script stopped on an error, the self-check still reports it.
  html +=
      "<script>\nif (/[#&]check/.test(location.hash) && !document.getElementById('btforge-check')) {\n"
      "  var pre = document.createElement('pre'); pre.id = 'btforge-check';\n"
      "  pre.textContent = JSON.stringify({errors: window.btforgeErrors.concat(['the viewer did not finish'])});\n"
      "  document.body.appendChild(pre); }\n</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace

std::string script_safe(std::string text) {
  std::string out;
  out.reserve(text.size());
  // '<' occurs only inside JSON strings, where \u003c is the same character.
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

ThreeJsLoad load_three_js() {
  const char* env = std::getenv("BTFORGE_THREE_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : kThreeDir;
  ThreeJsLoad load;
  ThreeJs js;
  bool ok = false;
  for (const auto& [file, text] : {std::pair<const char*, std::string*>{kThreeFile, &js.three},
                                   std::pair<const char*, std::string*>{kOrbitControlsFile, &js.orbit_controls}}) {
    const std::string path = dir + "/" + file;
    *text = read_file(path, ok);
    if (!ok || text->empty()) {
      load.error = "the 3D view needs three.js from Debian's libjs-three: cannot read " + path +
                   " (install it with `apt-get install libjs-three`, or set BTFORGE_THREE_DIR to a directory with " +
                   kThreeFile + " and " + kOrbitControlsFile + ")";
      return load;
    }
  }
  load.js = std::move(js);
  return load;
}

nlohmann::json recording_json(const Recording& r) {
  nlohmann::json j;
  j["format"] = 1;
  j["mode"] = "episode";
  j["title"] = r.domain + ": " + r.world + " episode, seed " + std::to_string(r.seed);
  j["domain"] = r.domain;
  j["world"] = r.world;
  j["seed"] = r.seed;
  j["outcome"] = r.outcome;
  j["reason"] = r.reason;
  j["ticks"] = r.ticks;
  j["tick_seconds"] = bt::kTickSeconds;
  nlohmann::json trees = nlohmann::json::array();
  for (const TreeVersion& v : r.trees)
    trees.push_back({{"from_tick", v.from_tick}, {"nodes", tree_json(v.tree, *r.vocabulary)}});
  j["trees"] = std::move(trees);
  nlohmann::json changes = nlohmann::json::array();
  for (const StatusChange& c : r.changes) changes.push_back({c.tick, c.version, c.node, static_cast<int>(c.to)});
  j["changes"] = std::move(changes);
  j["literals"] = r.literal_names;
  j["goal"] = r.goal;
  j["initial_true"] = r.initial_true;
  nlohmann::json truth = nlohmann::json::array();
  const std::vector<std::int32_t>* last = &r.initial_true;
  for (std::size_t t = 0; t < r.true_literals.size(); ++t) {
    if (r.true_literals[t] == *last) continue;
    truth.push_back({t, r.true_literals[t]});
    last = &r.true_literals[t];
  }
  j["true_literals"] = std::move(truth);
  nlohmann::json events = nlohmann::json::array();
  for (const Event& e : r.events) events.push_back({e.tick, to_string(e.kind), e.text});
  j["events"] = std::move(events);
  j["paused"] = r.paused;
  if (r.scene) {
    const SceneInfo& s = *r.scene;
    nlohmann::json spots = nlohmann::json::array();
    for (const auto& spot : s.spots)
      spots.push_back({{"name", spot.name}, {"x", spot.x}, {"y", spot.y}, {"yaw", spot.yaw}});
    std::vector<std::array<double, 3>> sizes = s.brick_sizes;
    sizes.resize(s.bricks.size(), s.brick_size);
    j["scene"] = {{"brick_size", s.brick_size},
                  {"table_height", s.table_height},
                  {"bricks", s.bricks},
                  {"brick_sizes", sizes},
                  {"spots", spots}};
    nlohmann::json initial_bricks = nlohmann::json::array();
    for (const Pose& p : r.initial.bricks) initial_bricks.push_back(pose_json(p));
    j["initial"] = {{"bricks", initial_bricks}, {"gripper", gripper_json(r.initial.gripper)}};
    nlohmann::json frames = nlohmann::json::array();
    std::vector<nlohmann::json> shown;
    for (const Pose& p : r.initial.bricks) shown.push_back(pose_json(p));
    nlohmann::json shown_gripper = gripper_json(r.initial.gripper);
    for (std::size_t t = 0; t < r.frames.size(); ++t) {
      nlohmann::json moved = nlohmann::json::array();
      for (std::size_t b = 0; b < r.frames[t].bricks.size() && b < shown.size(); ++b) {
        nlohmann::json p = pose_json(r.frames[t].bricks[b]);
        if (p == shown[b]) continue;
        nlohmann::json entry = nlohmann::json::array({b});
        entry.insert(entry.end(), p.begin(), p.end());
        moved.push_back(std::move(entry));
        shown[b] = std::move(p);
      }
      nlohmann::json g = gripper_json(r.frames[t].gripper);
      const bool gripper_moved = g != shown_gripper;
      if (moved.empty() && !gripper_moved) continue;
      frames.push_back({t, moved, gripper_moved ? g : nlohmann::json()});
      if (gripper_moved) shown_gripper = std::move(g);
    }
    j["frames"] = std::move(frames);
  } else {
    j["scene"] = nullptr;
  }
  return j;
}

std::string episode_page(const Recording& recording, const ThreeJs* three) {
  const nlohmann::json data = recording_json(recording);
  return page(data["title"].get<std::string>(), data, recording.scene ? three : nullptr);
}

std::string tree_page(const bt::Tree& tree, const bt::Vocabulary& vocabulary, const std::string& title,
                      int collapse_depth) {
  nlohmann::json data = {{"format", 1},
                         {"mode", "tree"},
                         {"title", title},
                         {"ticks", 0},
                         {"tick_seconds", bt::kTickSeconds},
                         {"collapse_depth", collapse_depth},
                         {"trees", nlohmann::json::array({{{"from_tick", 0}, {"nodes", tree_json(tree, vocabulary)}}})},
                         {"changes", nlohmann::json::array()},
                         {"events", nlohmann::json::array()}};
  return page(title, data, nullptr);
}

}  // namespace btforge::viewer
