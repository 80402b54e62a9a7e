#!/bin/sh
# Runs a test that needs an X display: as is when DISPLAY is set, under
# xvfb-run -a (a private Xvfb) when it is not, and exits 77 — CTest's skip
# code for these tests — when there is neither. -noreset: by default Xvfb
# resets when its last client disconnects, and a client that connects
# during the reset (the next viewer process of the test) is dropped with
# "bad X server connection".
if [ -n "${DISPLAY:-}" ]; then
    exec "$@"
fi
if command -v xvfb-run >/dev/null 2>&1; then
    exec xvfb-run -a -s "-screen 0 1920x1200x24 -noreset" "$@"
fi
echo "no X display and no xvfb-run: skipping" >&2
exit 77
