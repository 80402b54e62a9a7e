# The stress tier (label stress).
#
# test_stress.cpp: numerical stress at the sizes users reach, in every
# build flavour.
lq_add_gtest(stress_test_stress LABEL stress SOURCES test_stress.cpp)

# test_large_mesh.cpp: a 10 M-triangle mesh written, loaded through
# load_mesh, rotated and ray-cast (1 to 2 minutes on 2 cores, 1.5 GiB).
# Labels stress and large, so `-LE large` leaves it out. Not built under
# LIBQUAT_SANITIZE: ASan's shadow memory and slowdown would take it to
# several times the time and memory for no extra coverage (the same code
# runs sanitized on small meshes in the app and verify tiers).
if(TARGET lqapp_verify AND NOT LIBQUAT_SANITIZE)
    lq_add_gtest(stress_large_mesh LABEL stress SOURCES test_large_mesh.cpp)
    target_link_libraries(stress_large_mesh PRIVATE lqapp_verify)
    # Embree's BVH build and tracing use every core: CTest -j2 runs
    # nothing next to it.
    set_tests_properties(stress_large_mesh PROPERTIES
        LABELS "stress;large"
        PROCESSORS 2
        TIMEOUT 900)
endif()
