# CMake toolchain file: cross-compile for AArch64 Linux with Debian's
# gcc-aarch64-linux-gnu / g++-aarch64-linux-gnu, and run the built tests
# under qemu-user (qemu-aarch64 -L <sysroot>) when it is installed.
#
#   cmake -S . -B build/aarch64 \
#         -DCMAKE_TOOLCHAIN_FILE=libquat/cmake/toolchain-aarch64-linux-gnu.cmake
#
# LIBQUAT_CROSS_EXTRA_ROOTS (optional, a list): more prefixes holding
# AArch64 packages (e.g. a GoogleTest built for the target), searched
# like the sysroot.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(LIBQUAT_CROSS_TRIPLE aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${LIBQUAT_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${LIBQUAT_CROSS_TRIPLE}-g++)

# Debian's multiarch cross sysroot.
set(LIBQUAT_CROSS_SYSROOT /usr/${LIBQUAT_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH ${LIBQUAT_CROSS_SYSROOT} ${LIBQUAT_CROSS_EXTRA_ROOTS})
# Programs run on the build machine; libraries, headers and packages
# must be the target's, never the host's.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# add_test() commands of target executables run through the emulator.
find_program(LIBQUAT_QEMU_AARCH64 qemu-aarch64)
if(LIBQUAT_QEMU_AARCH64)
    set(CMAKE_CROSSCOMPILING_EMULATOR ${LIBQUAT_QEMU_AARCH64} -L ${LIBQUAT_CROSS_SYSROOT})
endif()
