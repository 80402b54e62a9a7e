# shellcheck shell=sh disable=SC2034 # the variables are for the sourcing script
# test-env.sh — sourced by the debian/tests scripts (run by autopkgtest, or
# directly by .ci/packages) that check the INSTALLED libquat packages.
# Sets:
#   PACKAGING_DIR   this directory (test sources)
#   WORKDIR         an empty scratch directory: $AUTOPKGTEST_TMP when
#                   autopkgtest provides one, else a fresh one removed on exit
#   MULTIARCH       the multiarch triplet libraries are installed under
#   UPSTREAM_VERSION  the installed libquat-dev's upstream version, when
#                   libquat-dev is installed
# and defines fail MESSAGE (print to stderr, exit 1).

PACKAGING_DIR=$(cd "$(dirname "$0")/../../tests/packaging" && pwd)

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

if [ -n "${AUTOPKGTEST_TMP:-}" ]; then
    WORKDIR=$AUTOPKGTEST_TMP
else
    WORKDIR=$(mktemp -d)
    trap 'rm -rf "$WORKDIR"' EXIT
fi

if command -v dpkg-architecture >/dev/null 2>&1; then
    MULTIARCH=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null)
else
    MULTIARCH=$(gcc -print-multiarch)
fi

UPSTREAM_VERSION=
if dpkg-query -W -f='${Status}' libquat-dev 2>/dev/null | grep -q ' installed$'; then
    UPSTREAM_VERSION=$(dpkg-query -W -f='${Version}' libquat-dev | sed -e 's/^[0-9]*://' -e 's/-[^-]*$//')
fi

# The installed files, never a build tree: refuse a search path override.
unset LD_LIBRARY_PATH PKG_CONFIG_PATH CMAKE_PREFIX_PATH
