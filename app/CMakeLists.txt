# The applications. app/common is shared by both and has no Qt and no
# Embree; each tool lives in its own folder and may use only common/ and
# the public libquat API.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

add_subdirectory(common)
if(LIBQUAT_BUILD_VERIFY)
    add_subdirectory(verify)
endif()
if(LIBQUAT_BUILD_VIEWER)
    add_subdirectory(viewer)
endif()
