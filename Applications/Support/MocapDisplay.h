// An X display for the programs that render (mocap-figure, mocap-editor). Debian's VTK has no
// OSMesa or EGL and aborts the whole process when it cannot open a display, so the display is
// checked (and, for batch work, made) before any render window exists.
#ifndef MocapDisplay_h
#define MocapDisplay_h

#include <string>

namespace mocap
{
namespace app
{
/**
 * Make sure an X display can be opened. When DISPLAY names one that opens, nothing is done.
 * When DISPLAY is unset or empty and `startPrivate` is true, a private Xvfb (found on PATH) is
 * started with a free display number and DISPLAY is set to it; it is stopped at exit. Returns
 * "" when a display is usable, otherwise one line saying what is wrong and what to install.
 */
std::string EnsureDisplay(bool startPrivate, int width = 1920, int height = 1080);

/// Whether an executable named `program` is on PATH.
bool OnPath(const std::string& program);
} // namespace app
} // namespace mocap

#endif
