# The simd tier (label simd): every batch op under every ISA the host
# supports, against the scalar core; the dispatch API; LIBQUAT_ISA.
#
# Build flavours worth running this tier in (see the report of the batch
# work for the exact commands): the default, -DLIBQUAT_DISPATCH=OFF, and
# all ISAs but scalar off (-DLIBQUAT_ENABLE_SSE2=OFF -DLIBQUAT_ENABLE_AVX2=OFF
# -DLIBQUAT_ENABLE_AVX512=OFF -DLIBQUAT_ENABLE_NEON=OFF). A build without any
# SIMD table defines LQ_TEST_SCALAR_ONLY, so the "a SIMD ISA was exercised"
# checks are skipped there and only there.

set(_simd_defs)
set(_lq_any_simd OFF)
if(LIBQUAT_ENABLE_SSE2 OR LIBQUAT_ENABLE_AVX2 OR LIBQUAT_ENABLE_AVX512 OR LIBQUAT_ENABLE_NEON)
    set(_lq_any_simd ON)
endif()
if(NOT _lq_any_simd OR (NOT LIBQUAT_DISPATCH AND NOT CMAKE_C_FLAGS MATCHES "-m(sse2|avx|arch)" AND
                         NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|aarch64"))
    list(APPEND _simd_defs LQ_TEST_SCALAR_ONLY)
endif()

# Cross-check of CPU detection against the kernel's view of the host, when
# the host is the target (not under an emulator or a cross build).
if(NOT CMAKE_CROSSCOMPILING AND EXISTS /proc/cpuinfo AND LIBQUAT_DISPATCH AND _lq_any_simd
   AND LIBQUAT_ENABLE_SSE2 AND LIBQUAT_ENABLE_AVX2 AND LIBQUAT_ENABLE_AVX512)
    file(READ /proc/cpuinfo _cpuinfo)
    set(_avx2 0)
    set(_avx512 0)
    if(_cpuinfo MATCHES " avx2 " AND _cpuinfo MATCHES " fma ")
        set(_avx2 1)
    endif()
    if(_cpuinfo MATCHES " avx512f " AND _cpuinfo MATCHES " avx512dq " AND _cpuinfo MATCHES " avx512bw "
       AND _cpuinfo MATCHES " avx512vl ")
        set(_avx512 1)
    endif()
    list(APPEND _simd_defs LQ_TEST_HOST_FLAGS LQ_TEST_HOST_AVX2=${_avx2} LQ_TEST_HOST_AVX512=${_avx512})
endif()

add_executable(simd_isa_report isa_report.c)
target_link_libraries(simd_isa_report PRIVATE libquat::libquat)

set(_lq_simd_tests batch_ops batch_more batch_large batch_slerp batch_args dispatch isa_env upper_state)
foreach(_t IN LISTS _lq_simd_tests)
    lq_add_gtest(simd_${_t} LABEL simd SOURCES test_${_t}.cpp)
    target_include_directories(simd_${_t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(simd_${_t} PRIVATE ${_simd_defs})
endforeach()
target_compile_definitions(simd_isa_env PRIVATE LQ_ISA_REPORT="$<TARGET_FILE:simd_isa_report>")
# Cross builds run the helper through the same emulator as the tests.
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" _lq_emu)
    target_compile_definitions(simd_isa_env PRIVATE LQ_ISA_REPORT_RUNNER="'${_lq_emu}' ")
endif()
add_dependencies(simd_isa_env simd_isa_report)

# `cmake --build <dir> --target simd_tier` builds just this tier: the CI
# flavour stages and the NEON cross run use it, so a new test here cannot
# be left out of their build.
add_custom_target(simd_tier)
foreach(_t IN LISTS _lq_simd_tests)
    add_dependencies(simd_tier simd_${_t})
endforeach()
add_dependencies(simd_tier simd_isa_report)
