# libquat: the C99 library. Depends on libm only.

set(LIBQUAT_ABI_VERSION 1.0.0)   # VERSION of libquat.so.1.x.y
set(LIBQUAT_SOVERSION 1)

configure_file(include/libquat/version.h.in
    ${CMAKE_CURRENT_BINARY_DIR}/include/libquat/version.h @ONLY)

set(LIBQUAT_PUBLIC_HEADERS
    include/libquat/libquat.h
    include/libquat/export.h
    include/libquat/types.h
    include/libquat/status.h
    include/libquat/quat.h
    include/libquat/convert.h
    include/libquat/transform.h
    include/libquat/euler.h
    include/libquat/interp.h
    include/libquat/dispatch.h
    include/libquat/batch.h
    ${CMAKE_CURRENT_BINARY_DIR}/include/libquat/version.h)

# The scalar core: the reference implementation every other path is
# checked against. Each module compiles its *.inc body once per precision.
# The build compiles them, with the loops of the scalar kernels, as one
# unit (src/scalar_unit.c says why); LIBQUAT_CORE_FILES are its parts.
set(LIBQUAT_CORE_SOURCES src/scalar_unit.c)
set(LIBQUAT_CORE_FILES
    src/core/status.c
    src/core/version.c
    src/core/quat_ops.c
    src/core/convert.c
    src/core/transform.c
    src/core/euler.c
    src/core/euler_names.c
    src/core/interp.c
    src/core/decompose.c
    src/core/eigen_sym4.c
    src/isa/scalar_loops.c)
set_source_files_properties(${LIBQUAT_CORE_FILES} PROPERTIES HEADER_FILE_ONLY ON)

# ---- batch paths: entry points, dispatch, one kernel table per ISA ------
# LIBQUAT_DISPATCH=ON: every enabled ISA file is compiled with its own
# flags and the CPU is queried at run time; the rest of the library stays
# at the baseline flags. OFF (embedded use): no CPU detection; an ISA is
# compiled only when the flags of the whole build already enable it (e.g.
# CFLAGS=-mavx2 -mfma), and the best of those is used.
option(LIBQUAT_DISPATCH "Choose the batch kernels at run time (CPUID)" ON)
set(_lq_x86 OFF)
set(_lq_arm64 OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86|x86)$")
    set(_lq_x86 ON)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
    set(_lq_arm64 ON)
endif()
option(LIBQUAT_ENABLE_SSE2 "Build the SSE2 batch kernels (x86)" ${_lq_x86})
option(LIBQUAT_ENABLE_AVX2 "Build the AVX2+FMA batch kernels (x86)" ${_lq_x86})
option(LIBQUAT_ENABLE_AVX512 "Build the AVX-512 batch kernels (x86)" ${_lq_x86})
option(LIBQUAT_ENABLE_NEON "Build the NEON batch kernels (AArch64)" ${_lq_arm64})

set(LIBQUAT_BATCH_SOURCES
    src/batch/batch_api.c
    src/batch/dispatch.c
    src/batch/cpu_x86.c
    src/isa/isa_scalar.c
    src/isa/isa_sse2.c
    src/isa/isa_avx2.c
    src/isa/isa_avx512.c
    src/isa/isa_neon.c)

# Per-file ISA flags, only with run-time dispatch (and only where the
# compiler targets x86). The ISA files keep -ffp-contract=off: their
# kernels repeat the scalar core's operations in its rounding, which is
# what makes them bit-identical to it (kernels.inc); fused multiply-adds
# are available to them explicitly through the lane shims.
if(LIBQUAT_DISPATCH AND _lq_x86 AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    if(CMAKE_SIZEOF_VOID_P EQUAL 4)
        set_source_files_properties(src/isa/isa_sse2.c PROPERTIES COMPILE_OPTIONS "-msse2")
    endif()
    set_source_files_properties(src/isa/isa_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    set_source_files_properties(src/isa/isa_avx512.c PROPERTIES
        COMPILE_OPTIONS "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mfma")
endif()

# The scalar unit without the SLP vectoriser (src/scalar_unit.c says why),
# and the scalar table without either vectoriser: LQ_ISA_SCALAR is the
# one-element-at-a-time path, and the compiler's packed instructions would
# make it a second, undeclared SIMD table (at -O3 GCC turned normalize's
# four divides into one packed divide).
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    set_source_files_properties(src/scalar_unit.c PROPERTIES COMPILE_OPTIONS "-fno-tree-slp-vectorize")
    set_source_files_properties(src/isa/isa_scalar.c PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize;-fno-tree-slp-vectorize")
endif()

find_library(LIBQUAT_LIBM m)

# Compiled once (position independent) and linked into both libraries.
add_library(libquat_objects OBJECT ${LIBQUAT_CORE_SOURCES} ${LIBQUAT_CORE_FILES} ${LIBQUAT_BATCH_SOURCES})
set_target_properties(libquat_objects PROPERTIES
    C_STANDARD 99
    C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF
    POSITION_INDEPENDENT_CODE ON
    C_VISIBILITY_PRESET hidden)
target_include_directories(libquat_objects
    PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
        $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    PRIVATE src/core src/isa src/batch)
target_compile_definitions(libquat_objects PRIVATE LQ_BUILDING_LIBRARY
    LQ_DISPATCH=$<BOOL:${LIBQUAT_DISPATCH}>
    LQ_WITH_SSE2=$<BOOL:${LIBQUAT_ENABLE_SSE2}>
    LQ_WITH_AVX2=$<BOOL:${LIBQUAT_ENABLE_AVX2}>
    LQ_WITH_AVX512=$<BOOL:${LIBQUAT_ENABLE_AVX512}>
    LQ_WITH_NEON=$<BOOL:${LIBQUAT_ENABLE_NEON}>)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(libquat_objects PRIVATE
        -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
        -Wdouble-promotion -Wconversion -Wno-sign-conversion
        # The scalar core is the oracle: no fused multiply-adds, so float
        # results do not depend on the compiler's contraction choices.
        -ffp-contract=off
        # errno from libm is never read; without this sqrt() cannot inline.
        -fno-math-errno
        # Calls between the library's own exported functions in one file
        # bind locally, so they inline (lq_quatf_vec into lq_quatf_rotate).
        -fno-semantic-interposition)
    if(LIBQUAT_WERROR)
        target_compile_options(libquat_objects PRIVATE -Werror)
    endif()
    # The kernels rely on -O3's complete unrolling of their short loops
    # (over matrix rows, a group's blocks, Shepperd's candidates) to keep
    # their operands in registers. Debian compiles at -O2, where GCC 12
    # leaves those loops rolled over stack arrays: AVX-512 to_mat3 and
    # mat3_to_quat, AVX2 transform_points took 2 to 2.8 times as long
    # (bench/README). The library's own -O3 comes after the caller's flags.
    if(LIBQUAT_OPTIMIZE)
        target_compile_options(libquat_objects PRIVATE $<$<NOT:$<CONFIG:Debug,MinSizeRel>>:-O3>)
    endif()
endif()

set(_lq_targets)
if(LIBQUAT_BUILD_SHARED)
    add_library(libquat_shared SHARED $<TARGET_OBJECTS:libquat_objects>)
    set_target_properties(libquat_shared PROPERTIES
        OUTPUT_NAME quat
        VERSION ${LIBQUAT_ABI_VERSION}
        SOVERSION ${LIBQUAT_SOVERSION}
        EXPORT_NAME libquat
        C_VISIBILITY_PRESET hidden)
    if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
        # The library's calls to its own exported functions in other files
        # (a kernel calling lq_quatf_to_mat3) bind at link time instead of
        # through the PLT; -fno-semantic-interposition does the same within
        # a file.
        target_link_options(libquat_shared PRIVATE -Wl,-Bsymbolic-functions)
    endif()
    list(APPEND _lq_targets libquat_shared)
endif()
if(LIBQUAT_BUILD_STATIC)
    add_library(libquat_static STATIC $<TARGET_OBJECTS:libquat_objects>)
    set_target_properties(libquat_static PROPERTIES
        OUTPUT_NAME quat
        EXPORT_NAME libquat_static)
    target_compile_definitions(libquat_static INTERFACE LQ_STATIC)
    list(APPEND _lq_targets libquat_static)
endif()

foreach(_t IN LISTS _lq_targets)
    target_include_directories(${_t} PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
        $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    if(LIBQUAT_LIBM)
        target_link_libraries(${_t} PRIVATE m)
    endif()
endforeach()
if(LIBQUAT_BUILD_STATIC AND LIBQUAT_LIBM)
    # A static archive carries no dependencies: consumers need -lm.
    target_link_libraries(libquat_static INTERFACE m)
endif()

# libquat::libquat is the shared library when built, else the static one.
if(LIBQUAT_BUILD_SHARED)
    add_library(libquat::libquat ALIAS libquat_shared)
else()
    add_library(libquat::libquat ALIAS libquat_static)
endif()
if(LIBQUAT_BUILD_STATIC)
    add_library(libquat::libquat_static ALIAS libquat_static)
endif()

# ---- install -------------------------------------------------------------
install(FILES ${LIBQUAT_PUBLIC_HEADERS}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/libquat
    COMPONENT dev)
install(TARGETS ${_lq_targets}
    EXPORT libquatTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT dev
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

include(CMakePackageConfigHelpers)
set(LIBQUAT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/libquat)
install(EXPORT libquatTargets
    NAMESPACE libquat::
    DESTINATION ${LIBQUAT_CMAKE_DIR}
    COMPONENT dev)
configure_package_config_file(cmake/libquatConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/libquatConfig.cmake
    INSTALL_DESTINATION ${LIBQUAT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/libquatConfigVersion.cmake
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMajorVersion)
install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/libquatConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/libquatConfigVersion.cmake
    DESTINATION ${LIBQUAT_CMAKE_DIR}
    COMPONENT dev)

# pkg-config: libdir/includedir relative to the prefix so the file stays
# correct when the package is relocated.
if(LIBQUAT_LIBM)
    set(LIBQUAT_PC_LIBS_PRIVATE "-lm")
endif()
# The prefix is written relative to the .pc file's own directory, so the
# file stays right when the tree is installed with `cmake --install --prefix`
# elsewhere than the configured prefix (or relocated, as a staged package).
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(LIBQUAT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
    set(LIBQUAT_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
    file(RELATIVE_PATH _lq_pc_up "/_p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/_p")
    string(REGEX REPLACE "/$" "" _lq_pc_up "${_lq_pc_up}")
    set(LIBQUAT_PC_PREFIX "\${pcfiledir}/${_lq_pc_up}")
    set(LIBQUAT_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
    set(LIBQUAT_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
    set(LIBQUAT_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(cmake/libquat.pc.in ${CMAKE_CURRENT_BINARY_DIR}/libquat.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/libquat.pc
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
    COMPONENT dev)

if(LIBQUAT_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
