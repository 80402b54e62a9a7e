# The app tier: app/common (meshes, mesh I/O, rotation input, keyframes,
# presets). Skipped when the applications are not built.
if(TARGET lqapp_common)
    foreach(_name mesh builtin_meshes mesh_io rotation_input keyframes presets)
        lq_add_gtest(app_test_${_name} LABEL app SOURCES test_${_name}.cpp)
        target_link_libraries(app_test_${_name} PRIVATE lqapp_common)
    endforeach()
    # Mesh I/O tests write their files into a scratch directory of their own.
    target_sources(app_test_mesh_io PRIVATE temp_dir.cpp)
endif()
