# The test suite. Tiers are CTest labels (DESIGN.md §6):
#   unit property oracle golden seed peerbugs api examples
# Run one tier: ctest -L unit. Property-test intensity: LIBQUAT_TEST_ITERS
# (default 1 = the CI amount; larger multiplies the case count), seed:
# LIBQUAT_TEST_SEED (printed on every failure).

find_package(GTest REQUIRED)

add_library(lq_test_support STATIC support/lq_test.cpp)
target_include_directories(lq_test_support PUBLIC support)
target_link_libraries(lq_test_support PUBLIC libquat::libquat GTest::gtest GTest::gtest_main)
set_target_properties(lq_test_support PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

# lq_add_gtest(<name> LABEL <tier> SOURCES <files...>)
# One executable per file group; each registered as a single CTest test so
# the suite stays fast to enumerate (gtest prints the individual cases).
function(lq_add_gtest name)
    cmake_parse_arguments(T "" "LABEL" "SOURCES" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE lq_test_support)
    set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${name} PRIVATE -Wall -Wextra)
        if(LIBQUAT_WERROR)
            target_compile_options(${name} PRIVATE -Werror)
        endif()
    endif()
    add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABEL}")
endfunction()

# A tier directory with its own CMakeLists.txt sets itself up (data files,
# extra targets); otherwise every test_*.cpp in it becomes one executable
# labelled with the tier's name.
foreach(tier unit property oracle golden seed peerbugs stress simd api examples app verify viewer fuzz)
    set(_dir ${CMAKE_CURRENT_SOURCE_DIR}/${tier})
    if(EXISTS ${_dir}/CMakeLists.txt)
        add_subdirectory(${tier})
    elseif(IS_DIRECTORY ${_dir})
        file(GLOB _srcs CONFIGURE_DEPENDS ${_dir}/test_*.cpp)
        foreach(_src IN LISTS _srcs)
            get_filename_component(_stem ${_src} NAME_WE)
            lq_add_gtest(${tier}_${_stem} LABEL ${tier} SOURCES ${_src})
        endforeach()
    endif()
endforeach()
