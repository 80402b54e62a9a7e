# The app tier: app/common (meshes, mesh I/O, rotation input, keyframes,
# presets). Skipped when the applications are not built.
if(TARGET lqapp_common)
    foreach(_name mesh builtin_meshes mesh_io mesh_stl_ascii mesh_memory rotation_input keyframes presets)
        lq_add_gtest(app_test_${_name} LABEL app SOURCES test_${_name}.cpp)
        target_link_libraries(app_test_${_name} PRIVATE lqapp_common)
    endforeach()
    # Mesh I/O tests write their files into a scratch directory of their own.
    foreach(_name mesh_io mesh_stl_ascii mesh_memory)
        target_sources(app_test_${_name} PRIVATE temp_dir.cpp)
    endforeach()
    # test_mesh_stl_ascii.cpp reads with OpenMesh itself as an oracle, and
    # GCC's -Wmaybe-uninitialized fires inside OpenMesh's property code
    # (VectorT's deliberately uninitialised default constructor), as for
    # app/common/mesh_io.cpp.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        set_source_files_properties(test_mesh_stl_ascii.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
    endif()
    # Replaces the global operator new/delete to count heap bytes.
    target_sources(app_test_mesh_memory PRIVATE heap_counter.cpp)
endif()
