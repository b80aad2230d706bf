#pragma once
// The desktop viewer: `lfmview scene.lfm [options]` opens a GLFW window with an orbit camera.

#include <string>

namespace lfm::app {

// Runs the viewer with the command line lfmview_main.cpp was given (neither --benchmark nor
// --screenshot). Returns the process exit code (0 when the window was closed).
int runViewerCommand(int argc, char** argv);

// The viewer's part of `lfmview --help`.
std::string viewerUsage();

}  // namespace lfm::app
