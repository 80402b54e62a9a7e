# The verify tier: quat-verify's library (ray grid, comparator, Embree
# scene, rotation paths, report), every named check in process, and the
# command line (exit codes, messages, JSON, PNG images) through the binary.
# Tests run at --resolution 64 to keep the tier fast.
if(TARGET lqapp_verify)
    lq_add_gtest(verify_units LABEL verify SOURCES
        test_ray_grid.cpp
        test_compare.cpp
        test_embree_scene.cpp
        test_rotate.cpp
        test_report.cpp)
    target_link_libraries(verify_units PRIVATE lqapp_verify)

    lq_add_gtest(verify_checks LABEL verify SOURCES test_checks.cpp)
    target_link_libraries(verify_checks PRIVATE lqapp_verify)

    find_package(Python3 COMPONENTS Interpreter)
    lq_add_gtest(verify_cli LABEL verify SOURCES test_cli.cpp)
    target_link_libraries(verify_cli PRIVATE lqapp_verify)
    add_dependencies(verify_cli quat-verify)
    target_compile_definitions(verify_cli PRIVATE
        QUAT_VERIFY_EXE="$<TARGET_FILE:quat-verify>"
        PYTHON3_EXE="$<IF:$<BOOL:${Python3_FOUND}>,${Python3_EXECUTABLE},>")
    # Scratch files (meshes, JSON, PNGs) stay in the build tree.
    set_tests_properties(verify_cli PROPERTIES ENVIRONMENT "TEST_TMPDIR=${CMAKE_CURRENT_BINARY_DIR}/scratch")
endif()
