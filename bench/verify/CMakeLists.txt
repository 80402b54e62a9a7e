# quat-verify's throughput: rays per second on a built-in sphere of over a
# million triangles, the scene build, and the wall time of the --paper
# checks at the default resolution. Run: bench_verify (Google Benchmark).
if(TARGET lqapp_verify)
    find_package(benchmark REQUIRED)
    add_executable(bench_verify bench_verify.cpp)
    target_link_libraries(bench_verify PRIVATE lqapp_verify benchmark::benchmark)
    set_target_properties(bench_verify PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(bench_verify PRIVATE -Wall -Wextra)
        if(LIBQUAT_WERROR)
            target_compile_options(bench_verify PRIVATE -Werror)
        endif()
    endif()
endif()
