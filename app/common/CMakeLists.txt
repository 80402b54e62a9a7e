# lqapp_common: the application code shared by quat-verify and quat-viewer
# (meshes, mesh I/O through OpenMesh, rotation input, keyframe tracks,
# presets). No Qt and no Embree, so it is unit-testable on its own.
find_package(OpenMesh CONFIG REQUIRED)

add_library(lqapp_common STATIC
    mesh.cpp
    mesh_build.cpp
    mesh_io.cpp
    mesh_prescan.cpp
    mesh_prescan_text.cpp
    mesh_prescan_obj.cpp
    mesh_prescan_off.cpp
    mesh_prescan_ply.cpp
    mesh_prescan_stl.cpp
    mesh_prescan_memory.cpp
    builtin_meshes.cpp
    rotation_input.cpp
    keyframes.cpp
    presets.cpp)

# `#include "common/mesh.h"` from every tool and test.
target_include_directories(lqapp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# OpenMesh stays an implementation detail of mesh_io.cpp, but consumers that
# link the static archive need its symbols too.
target_link_libraries(lqapp_common PUBLIC libquat::libquat OpenMeshCore)
set_target_properties(lqapp_common PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_STANDARD 17
    CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(lqapp_common PRIVATE -Wall -Wextra)
    if(LIBQUAT_WERROR)
        target_compile_options(lqapp_common PRIVATE -Werror)
    endif()
endif()
# OpenMesh's VectorT has a deliberately uninitialised default constructor,
# which GCC's -Wmaybe-uninitialized flags inside OpenMesh's own property
# code instantiated in this file (a false positive in a system header that
# no pragma can reach, since it fires in inlined library code).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties(mesh_io.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
