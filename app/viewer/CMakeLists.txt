# quat-viewer: Qt 5 + VTK 9.1 desktop app comparing interpolation schemes.
#
# Three targets, so the architecture is visible and tests link only what
# they need:
#   quat_viewer_scene  scene model and scene file (lqapp_common + QtCore; no
#                      widgets, no VTK, no display) — unit tested and fuzzable
#   quat_viewer_core   everything that renders or has widgets (VTK, Qt Widgets)
#   quat-viewer        main.cpp: command line, headless modes, the window
find_package(Qt5 COMPONENTS Core Gui Widgets REQUIRED)
# Only the modules used: asking for all of Debian's VTK drags in optional
# wrappers (Java, Python) whose config files complain.
find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore
    CommonDataModel
    CommonExecutionModel
    ChartsCore
    GUISupportQt
    InteractionStyle
    IOImage
    IOOggTheora
    RenderingAnnotation
    RenderingContext2D
    RenderingContextOpenGL2
    RenderingCore
    RenderingFreeType
    RenderingOpenGL2
    ViewsContext2D)
find_package(X11 REQUIRED)

set(_viewer_warnings "")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set(_viewer_warnings -Wall -Wextra)
    if(LIBQUAT_WERROR)
        list(APPEND _viewer_warnings -Werror)
    endif()
endif()

add_library(quat_viewer_scene STATIC
    scene_model.cpp
    scene_file.cpp
    command_line.cpp)
target_include_directories(quat_viewer_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quat_viewer_scene PUBLIC lqapp_common Qt5::Core)
target_compile_options(quat_viewer_scene PRIVATE ${_viewer_warnings})

add_library(quat_viewer_core STATIC
    animation_clock.cpp
    display_check.cpp
    export_options_dialog.cpp
    export_run.cpp
    gimbal_view.cpp
    keyframe_editor.cpp
    main_window.cpp
    mesh_to_vtk.cpp
    plots.cpp
    readouts.cpp
    scene_view.cpp
    verify_runner.cpp
    view_strip.cpp)
set_target_properties(quat_viewer_core PROPERTIES AUTOMOC ON)
target_link_libraries(quat_viewer_core PUBLIC
    quat_viewer_scene Qt5::Widgets ${VTK_LIBRARIES} X11::X11)
target_compile_options(quat_viewer_core PRIVATE ${_viewer_warnings})

add_executable(quat-viewer main.cpp)
set_target_properties(quat-viewer PROPERTIES AUTOMOC ON)
target_link_libraries(quat-viewer PRIVATE quat_viewer_core)
target_compile_options(quat-viewer PRIVATE ${_viewer_warnings})

# Without this VTK's factories return null render windows and mappers.
vtk_module_autoinit(TARGETS quat_viewer_core quat-viewer MODULES ${VTK_LIBRARIES})

install(TARGETS quat-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES quat-viewer.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES quat-viewer.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES quat-viewer.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
