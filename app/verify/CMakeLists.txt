# quat-verify: ray-casts meshes rotated through libquat with Embree and
# compares the hits (see quat-verify.1). lqapp_verify is the tool without
# its command line, so tests and the benchmark link the same code.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)

add_library(lqapp_verify STATIC
    embree_scene.cpp
    ray_grid.cpp
    trace.cpp
    compare.cpp
    rotate.cpp
    images.cpp
    verifier.cpp
    checks.cpp
    report.cpp
    cli.cpp
    run.cpp)
target_include_directories(lqapp_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(lqapp_verify PUBLIC lqapp_common libquat::libquat embree TBB::tbb PRIVATE PNG::PNG)
target_compile_definitions(lqapp_verify PRIVATE QUAT_VERIFY_VERSION="${PROJECT_VERSION}")
set_target_properties(lqapp_verify PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    POSITION_INDEPENDENT_CODE ON)

add_executable(quat-verify main.cpp)
target_link_libraries(quat-verify PRIVATE lqapp_verify)
set_target_properties(quat-verify PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    foreach(_t lqapp_verify quat-verify)
        target_compile_options(${_t} PRIVATE -Wall -Wextra)
        if(LIBQUAT_WERROR)
            target_compile_options(${_t} PRIVATE -Werror)
        endif()
    endforeach()
endif()

install(TARGETS quat-verify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES quat-verify.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
