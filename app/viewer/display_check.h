// Whether an X display can be reached. Debian's VTK has no EGL or OSMesa
// back end and aborts the process when it cannot open a display, and Qt's
// xcb platform does the same, so this is asked before any window exists.
#pragma once

#include <string>

namespace quatviewer {

// True when $DISPLAY is set and an X connection to it opens. Otherwise
// false, with `why` saying which of the two failed.
bool display_reachable(std::string& why);

// The sentence printed when there is no display.
std::string no_display_message(const std::string& why);

}  // namespace quatviewer
