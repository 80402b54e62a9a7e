#!/bin/sh
# Runs a test that needs an X display: as is when DISPLAY is set, under
# xvfb-run -a (a private Xvfb) when it is not, and exits 77 — CTest's skip
# code for these tests — when there is neither.
if [ -n "${DISPLAY:-}" ]; then
    exec "$@"
fi
if command -v xvfb-run >/dev/null 2>&1; then
    exec xvfb-run -a -s "-screen 0 1920x1200x24" "$@"
fi
echo "no X display and no xvfb-run: skipping" >&2
exit 77
