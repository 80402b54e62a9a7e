#include "display_check.h"

#include <X11/Xlib.h>

#include <cstdlib>

namespace quatviewer {

bool display_reachable(std::string& why)
{
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name) {
        why = "DISPLAY is not set";
        return false;
    }
    Display* d = XOpenDisplay(name);
    if (!d) {
        why = std::string("cannot open X display \"") + name + "\"";
        return false;
    }
    XCloseDisplay(d);
    return true;
}

std::string no_display_message(const std::string& why)
{
    return "quat-viewer: no display (" + why +
           "); run it under xvfb-run -a, or use a desktop session. For pictures without a desktop: "
           "xvfb-run -a quat-viewer --screenshot OUT.png";
}

}  // namespace quatviewer
