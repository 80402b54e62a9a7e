# A CMake project that uses the INSTALLED libquat through
# find_package(libquat CONFIG): the shared library (libquat::libquat) and
# the static one (libquat::libquat_static), both running consumer.c.
cmake_minimum_required(VERSION 3.16)
project(libquat_packaging_consumer LANGUAGES C)

find_package(libquat 1.0 CONFIG REQUIRED)
message(STATUS "libquat ${libquat_VERSION} from ${libquat_DIR}")

set(_consumer_src ${CMAKE_CURRENT_SOURCE_DIR}/../consumer.c)
find_library(_libm m)

add_executable(consumer_shared ${_consumer_src})
target_link_libraries(consumer_shared PRIVATE libquat::libquat)

add_executable(consumer_static ${_consumer_src})
target_link_libraries(consumer_static PRIVATE libquat::libquat_static)

foreach(_t consumer_shared consumer_static)
    set_target_properties(${_t} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(${_t} PRIVATE -Wall -Wextra -Wpedantic -Werror)
    if(_libm)
        target_link_libraries(${_t} PRIVATE ${_libm})
    endif()
endforeach()
