# Fuzz targets (label `fuzz`). Each target is one LLVMFuzzerTestOneInput.
#   -DLIBQUAT_FUZZ=ON (clang): real libFuzzer binaries; run one with
#       build/tests/fuzz/fuzz_core -max_total_time=600 <corpus copy>
#   otherwise: the same code linked with replay_main.cpp, so every build
#       (gcc too) replays the committed corpus and crash reproducers.
# Either way CTest replays corpus/<target>/ and regressions/<target>/.
# .ci/fuzz runs each target for a bounded time in CI.

set(_lq_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

# lq_add_fuzz_target(<name> SOURCES <files...> LIBS <targets...>)
function(lq_add_fuzz_target name)
    cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${F_SOURCES})
    target_link_libraries(${name} PRIVATE ${F_LIBS})
    target_include_directories(${name} PRIVATE ${_lq_fuzz_dir})
    set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(${name} PRIVATE -Wall -Wextra $<$<BOOL:${LIBQUAT_WERROR}>:-Werror>)
    if(LIBQUAT_FUZZ)
        target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
        target_link_options(${name} PRIVATE -fsanitize=fuzzer)
        set(_runner ${name} -runs=0)
    else()
        target_sources(${name} PRIVATE ${_lq_fuzz_dir}/replay_main.cpp)
        set(_runner ${name})
    endif()
    set(_inputs ${_lq_fuzz_dir}/corpus/${name})
    if(IS_DIRECTORY ${_lq_fuzz_dir}/regressions/${name})
        list(APPEND _inputs ${_lq_fuzz_dir}/regressions/${name})
    endif()
    add_test(NAME fuzz_replay_${name} COMMAND ${_runner} ${_inputs})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz)
endfunction()

lq_add_fuzz_target(fuzz_core SOURCES fuzz_core.cpp LIBS libquat::libquat)

# The parsers of untrusted input in app/common.
if(TARGET lqapp_common)
    lq_add_fuzz_target(fuzz_mesh_load SOURCES fuzz_mesh_load.cpp LIBS lqapp_common)
    lq_add_fuzz_target(fuzz_rotation_input SOURCES fuzz_rotation_input.cpp LIBS lqapp_common)
endif()

# Every batch operation under every ISA against the scalar core.
lq_add_fuzz_target(fuzz_batch SOURCES fuzz_batch.cpp LIBS libquat::libquat)

# The viewer's scene-file parser (QtCore only, no display), when the
# viewer is configured.
if(TARGET quat_viewer_scene)
    lq_add_fuzz_target(fuzz_scene_file SOURCES fuzz_scene_file.cpp LIBS quat_viewer_scene)
endif()
