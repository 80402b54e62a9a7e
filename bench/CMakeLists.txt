# bench/: libquat's batch kernels × ISA × size against Eigen, GLM, cglm and
# a plain C loop, and the memory limit (lq_bench); the paper's
# operation-count tables by counting (lq_opcount). Built only with
# LIBQUAT_BUILD_BENCH=ON and run on demand (bench/run); never part of the
# test suite.
#
# Flags. libquat is measured as built (the distribution's baseline flags,
# no -march; AVX2 / AVX-512 through run-time dispatch). The peers are
# compiled -O3 -march=x86-64-v3 (per-target options on their translation
# units only), the flags the issue fixes for them. The harness itself
# stays at the baseline flags: it calls both through plain C functions.

find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CGLM REQUIRED IMPORTED_TARGET cglm)

set(_lq_bench_warn)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set(_lq_bench_warn -Wall -Wextra)
    if(LIBQUAT_WERROR)
        list(APPEND _lq_bench_warn -Werror)
    endif()
endif()

# ---- the peers, at their fixed flags -----------------------------------------
set(LQ_BENCH_PEER_FLAGS -O3 -march=x86-64-v3)
set(_lq_peer_sources peers/peer_plainc.c peers/peer_cglm.c peers/peer_eigen.cpp peers/peer_glm.cpp)
add_library(lq_bench_peers STATIC ${_lq_peer_sources})
# The same peers with the compiler's vectorisers and their own SIMD code
# off: their scalar code, which libquat's scalar ISA is compared with
# (peer_api.h). A
# shared library of hidden symbols, so its Eigen/GLM instantiations stay
# apart from the vectorised ones.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(LQ_BENCH_NOVEC_FLAGS -fno-tree-vectorize -fno-tree-slp-vectorize)
else()
    set(LQ_BENCH_NOVEC_FLAGS -fno-vectorize -fno-slp-vectorize)
endif()
# Their scalar code a second time at libquat's own instruction set
# (baseline x86-64, no -march, so no FMA and no VEX): "-base", which
# separates the code from the instruction set (peer_api.h).
set(LQ_BENCH_BASE_PEER_FLAGS -O3)
foreach(_peers lq_bench_peers_scalar lq_bench_peers_base)
    add_library(${_peers} SHARED ${_lq_peer_sources})
    target_compile_definitions(${_peers} PRIVATE LQ_PEER_SCALAR_BUILD)
    set_target_properties(${_peers} PROPERTIES
        C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    target_compile_options(${_peers} PRIVATE ${LQ_BENCH_NOVEC_FLAGS})
endforeach()
target_compile_definitions(lq_bench_peers_base PRIVATE LQ_PEER_BASE_BUILD)
foreach(_peers lq_bench_peers lq_bench_peers_scalar lq_bench_peers_base)
    target_include_directories(${_peers} PUBLIC peers)
    target_link_libraries(${_peers} PRIVATE Eigen3::Eigen glm::glm PkgConfig::CGLM m)
    set_target_properties(${_peers} PROPERTIES C_STANDARD 99 CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(${_peers} PRIVATE ${_lq_bench_warn})
endforeach()
target_compile_options(lq_bench_peers PRIVATE ${LQ_BENCH_PEER_FLAGS})
target_compile_options(lq_bench_peers_scalar PRIVATE ${LQ_BENCH_PEER_FLAGS})
target_compile_options(lq_bench_peers_base PRIVATE ${LQ_BENCH_BASE_PEER_FLAGS})

# ---- the benchmark harness -----------------------------------------------
add_executable(lq_bench
    harness/main.cpp
    harness/benchmarks.cpp
    harness/check_peers.cpp
    harness/inputs.cpp
    limits/divider.cpp)
target_link_libraries(lq_bench PRIVATE lq_bench_peers lq_bench_peers_scalar lq_bench_peers_base libquat::libquat benchmark::benchmark)
set_target_properties(lq_bench PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(lq_bench PRIVATE ${_lq_bench_warn})
target_include_directories(lq_bench PRIVATE harness limits)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # sqrt as one instruction, as in libquat (its -fno-math-errno).
    set_source_files_properties(limits/divider.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
endif()
# Rotate's data movement alone at each x86 SIMD ISA (limits/moves_body.inc):
# libquat's own lane shims, each file at its ISA's flags as in the library;
# the streamed operations' memory traffic alone (limits/traffic.cpp,
# whole-line AVX-512 streaming stores); and the issue rate of 256-bit
# arithmetic and shuffles (limits/pipes_avx2.c).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    add_library(lq_bench_moves STATIC limits/moves_sse2.c limits/moves_avx2.c limits/pipes_avx2.c limits/moves_avx512.c
        limits/traffic_avx512.c)
    target_include_directories(lq_bench_moves PRIVATE ${PROJECT_SOURCE_DIR}/libquat/src/isa)
    set_target_properties(lq_bench_moves PROPERTIES C_STANDARD 99)
    target_compile_options(lq_bench_moves PRIVATE ${_lq_bench_warn} -O3)
    set_source_files_properties(limits/moves_sse2.c PROPERTIES COMPILE_OPTIONS "-msse2")
    set_source_files_properties(limits/moves_avx2.c limits/pipes_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    set_source_files_properties(limits/moves_avx512.c limits/traffic_avx512.c PROPERTIES
        COMPILE_OPTIONS "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mfma")
    target_sources(lq_bench PRIVATE limits/moves.cpp limits/traffic.cpp)
    target_link_libraries(lq_bench PRIVATE lq_bench_moves)
    target_compile_definitions(lq_bench PRIVATE LQ_BENCH_MOVES)
endif()

# What the table header states about the builds.
if(CMAKE_BUILD_TYPE)
    string(TOUPPER "${CMAKE_BUILD_TYPE}" _lq_bt)
    set(_lq_cflags "${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${_lq_bt}}")
    set(_lq_bt_name "${CMAKE_BUILD_TYPE}")
else()
    set(_lq_cflags "${CMAKE_C_FLAGS}")
    set(_lq_bt_name "none")
endif()
string(STRIP "${_lq_cflags}" _lq_cflags)
string(REPLACE ";" " " _lq_peer_flags "${LQ_BENCH_PEER_FLAGS}")
string(REPLACE ";" " " _lq_novec_flags "${LQ_BENCH_NOVEC_FLAGS}")
string(REPLACE ";" " " _lq_base_flags "${LQ_BENCH_BASE_PEER_FLAGS}")
set(LQ_BENCH_INFO_PEERS "${_lq_peer_flags} (the -scalar peers add ${_lq_novec_flags} and their own SIMD off: EIGEN_DONT_VECTORIZE, GLM_FORCE_PURE, cglm's __SSE__.. macros undefined; the -base peers are the -scalar code at ${_lq_base_flags} ${_lq_novec_flags}, no -march)")
set(_lq_own_opt)
if(LIBQUAT_OPTIMIZE AND NOT _lq_bt_name MATCHES "^(Debug|MinSizeRel)$")
    set(_lq_own_opt " -O3")
endif()
set(LQ_BENCH_INFO_LIBQUAT "${_lq_bt_name} (${_lq_cflags} -ffp-contract=off -fno-math-errno -fno-semantic-interposition${_lq_own_opt}; the scalar unit -fno-tree-slp-vectorize, the scalar table -fno-tree-vectorize -fno-tree-slp-vectorize), no -march; the ISA files add their own -m flags, chosen at run time")
set(LQ_BENCH_INFO_COMPILERS "${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION}, ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
configure_file(harness/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.h @ONLY)
target_include_directories(lq_bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# ---- operation counts ----------------------------------------------------------
# Compiles libquat's scalar core bodies (src/core/*.inc) over a counting
# number type. Links the static library for the core's internal helpers,
# which the shared library does not export.
if(TARGET libquat_static)
    add_executable(lq_opcount opcount/opcount_main.cpp opcount/counted_core.cpp)
    target_include_directories(lq_opcount PRIVATE ${PROJECT_SOURCE_DIR}/libquat/src/core)
    target_link_libraries(lq_opcount PRIVATE libquat_static)
    set_target_properties(lq_opcount PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    # As the library: no fused multiply-adds, so the counted build's
    # results can be checked bit for bit against it.
    target_compile_options(lq_opcount PRIVATE ${_lq_bench_warn} -ffp-contract=off)
else()
    message(STATUS "bench: lq_opcount needs LIBQUAT_BUILD_STATIC=ON; not built")
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/verify/CMakeLists.txt)
    add_subdirectory(verify)
endif()
add_subdirectory(viewer)
