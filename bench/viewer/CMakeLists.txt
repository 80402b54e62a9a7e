# quat-viewer's speed: the per-frame CPU work of rotating a ~1 M-vertex
# mesh through libquat's batch path (bench_viewer_rotate, Google Benchmark),
# and the window's frame rate with a ~100 k-triangle mesh in two views
# (bench_viewer_fps, needs X; under Xvfb it measures Mesa's software GL).
if(TARGET quat_viewer_core)
    find_package(benchmark REQUIRED)
    set(_bench_viewer_warn)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        set(_bench_viewer_warn -Wall -Wextra $<$<BOOL:${LIBQUAT_WERROR}>:-Werror>)
    endif()

    add_executable(bench_viewer_rotate bench_viewer_rotate.cpp)
    target_link_libraries(bench_viewer_rotate PRIVATE quat_viewer_core benchmark::benchmark)
    set_target_properties(bench_viewer_rotate PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(bench_viewer_rotate PRIVATE ${_bench_viewer_warn})

    add_executable(bench_viewer_fps bench_viewer_fps.cpp)
    target_link_libraries(bench_viewer_fps PRIVATE quat_viewer_core)
    set_target_properties(bench_viewer_fps PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(bench_viewer_fps PRIVATE ${_bench_viewer_warn})
endif()
