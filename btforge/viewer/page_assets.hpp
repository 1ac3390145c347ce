#pragma once
// The page's own script and style, compiled in from btforge/viewer/page/ (btforge/viewer/CMakeLists.txt
// generates the definitions), so the binary writes pages wherever it is installed.
namespace btforge::viewer::assets {
extern const char* const kViewerCss;
extern const char* const kViewerJs;
extern const char* const kScene3dJs;
}  // namespace btforge::viewer::assets
