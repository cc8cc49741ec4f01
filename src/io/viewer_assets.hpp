#pragma once
// The viewer page's code and style, and three.js, embedded at build time by
// CMakeLists.txt (from Debian's libjs-three and src/io/viewer/).

namespace grasp::viewer_assets {

extern const char* const kThreeJs;          // three.min.js (r111)
extern const char* const kOrbitControlsJs;  // examples/js/controls/OrbitControls.js
extern const char* const kViewerJs;         // src/io/viewer/viewer.js
extern const char* const kViewerCss;        // src/io/viewer/viewer.css

}  // namespace grasp::viewer_assets
