cmake_minimum_required(VERSION 3.25)

# The project version is the release number; the shared library's ABI
# version (SOVERSION 1, VERSION 1.x.y) is set apart in libquat/CMakeLists.txt.
project(libquat
    VERSION 1.0.0
    DESCRIPTION "Quaternion and rotation library in C99"
    LANGUAGES C)

include(GNUInstallDirs)
include(CMakeDependentOption)

option(LIBQUAT_BUILD_SHARED "Build libquat.so" ON)
option(LIBQUAT_BUILD_STATIC "Build libquat.a" ON)
option(LIBQUAT_BUILD_TESTS "Build the test suite (needs GoogleTest and a C++ compiler)" ON)
option(LIBQUAT_BUILD_EXAMPLES "Build libquat/examples" ON)
option(LIBQUAT_WERROR "Treat compiler warnings as errors" OFF)
# The library at -O3 whatever the build type's level (except Debug and
# MinSizeRel): its kernels are written for it (libquat/CMakeLists.txt).
option(LIBQUAT_OPTIMIZE "Compile libquat at -O3 in every build type but Debug and MinSizeRel" ON)
option(LIBQUAT_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# The applications (C++17): app/common (OpenMesh), quat-verify (Embree,
# TBB, libpng) and quat-viewer (Qt 5, VTK 9). LIBQUAT_BUILD_APPS=OFF is the
# library-only lane: no dependency beyond a C compiler and libm.
option(LIBQUAT_BUILD_APPS "Build app/: quat-verify and quat-viewer" ON)
cmake_dependent_option(LIBQUAT_BUILD_VERIFY "Build quat-verify (Embree)" ON "LIBQUAT_BUILD_APPS" OFF)
cmake_dependent_option(LIBQUAT_BUILD_VIEWER "Build quat-viewer (Qt 5 + VTK 9)" ON "LIBQUAT_BUILD_APPS" OFF)
# libFuzzer targets in tests/fuzz (clang only); without it the same
# targets replay their corpora as ordinary tests.
option(LIBQUAT_FUZZ "Build tests/fuzz as libFuzzer binaries (clang)" OFF)
if(LIBQUAT_FUZZ)
    if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "LIBQUAT_FUZZ needs clang (CC=clang CXX=clang++)")
    endif()
    # Coverage instrumentation for everything the targets call (the
    # library and app/common), so the fuzzer is guided through them too.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# bench/: run on demand, never part of the test suite's pass/fail.
option(LIBQUAT_BUILD_BENCH "Build bench/ (Google Benchmark, Eigen, GLM, cglm)" OFF)

if(NOT LIBQUAT_BUILD_SHARED AND NOT LIBQUAT_BUILD_STATIC)
    message(FATAL_ERROR "at least one of LIBQUAT_BUILD_SHARED / LIBQUAT_BUILD_STATIC must be ON")
endif()

# Only a default: a build type given by the caller (Debian passes its own
# flags with CMAKE_BUILD_TYPE=None) is left alone.
get_property(_lq_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT _lq_multi_config AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_C_FLAGS)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

if(LIBQUAT_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(libquat)

if(LIBQUAT_BUILD_APPS)
    enable_language(CXX)
    add_subdirectory(app)
endif()

if(LIBQUAT_BUILD_BENCH)
    enable_language(CXX)
    add_subdirectory(bench)
endif()

if(LIBQUAT_BUILD_TESTS)
    enable_language(CXX)
    enable_testing()
    add_subdirectory(tests)
endif()
