# The viewer tier: quat-viewer's scene file and model (QtCore only, no
# display), its pure helpers (no window), its command line (the binary run
# without a display), its rendering (the binary run under X) and its
# window driven in-process (Qt Test, under X).
# Skipped when the viewer is not built.
if(TARGET quat-viewer)
    # Qt's imported targets are local to the directory that found them.
    find_package(Qt5 COMPONENTS Core Gui REQUIRED)

    # No display needed.
    lq_add_gtest(viewer_test_scene_file LABEL viewer SOURCES test_scene_file.cpp)
    target_link_libraries(viewer_test_scene_file PRIVATE quat_viewer_scene)

    lq_add_gtest(viewer_test_scene_model LABEL viewer SOURCES test_scene_model.cpp test_command_line.cpp)
    target_link_libraries(viewer_test_scene_model PRIVATE quat_viewer_scene)

    lq_add_gtest(viewer_test_helpers LABEL viewer SOURCES test_helpers.cpp test_export_options.cpp)
    target_link_libraries(viewer_test_helpers PRIVATE quat_viewer_core)

    # The binary, run without a display: argument errors, missing files and
    # the no-display message must all work on a machine with no X at all.
    lq_add_gtest(viewer_test_cli LABEL viewer SOURCES test_cli.cpp viewer_process.cpp)
    target_link_libraries(viewer_test_cli PRIVATE Qt5::Core)
    target_compile_definitions(viewer_test_cli PRIVATE QUAT_VIEWER_EXE="$<TARGET_FILE:quat-viewer>")
    add_dependencies(viewer_test_cli quat-viewer)

    # The Verify action against the real quat-verify, when it is built.
    if(TARGET quat-verify)
        lq_add_gtest(viewer_test_verify_run LABEL viewer SOURCES test_verify_run.cpp)
        target_link_libraries(viewer_test_verify_run PRIVATE quat_viewer_core)
        target_compile_definitions(viewer_test_verify_run PRIVATE QUAT_VERIFY_EXE="$<TARGET_FILE:quat-verify>")
        add_dependencies(viewer_test_verify_run quat-verify)
    endif()

    # The binary rendering: needs X. The wrapper starts Xvfb through
    # xvfb-run -a when DISPLAY is unset, and exits 77 (skip) when neither
    # exists, so a package build on a machine without X skips cleanly.
    add_executable(viewer_test_render test_render.cpp viewer_process.cpp)
    target_link_libraries(viewer_test_render PRIVATE lq_test_support Qt5::Gui)
    set_target_properties(viewer_test_render PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(viewer_test_render PRIVATE -Wall -Wextra $<$<BOOL:${LIBQUAT_WERROR}>:-Werror>)
    endif()
    target_compile_definitions(viewer_test_render PRIVATE QUAT_VIEWER_EXE="$<TARGET_FILE:quat-viewer>")
    add_dependencies(viewer_test_render quat-viewer)
    add_test(NAME viewer_test_render
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:viewer_test_render> --gtest_brief=1)
    set_tests_properties(viewer_test_render PROPERTIES LABELS viewer SKIP_RETURN_CODE 77 TIMEOUT 120)

    # The window driven in-process with Qt Test: playback, scrubbing,
    # schemes, key editing, bad files, drag and drop, scene files, recent
    # files, docks and the export dialog. Needs X, like viewer_test_render.
    find_package(Qt5 COMPONENTS Test REQUIRED)
    add_executable(viewer_test_gui test_gui.cpp)
    target_link_libraries(viewer_test_gui PRIVATE quat_viewer_core Qt5::Test)
    set_target_properties(viewer_test_gui PROPERTIES AUTOMOC ON CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(viewer_test_gui PRIVATE -Wall -Wextra $<$<BOOL:${LIBQUAT_WERROR}>:-Werror>)
    endif()
    add_test(NAME viewer_test_gui
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:viewer_test_gui>)
    set_tests_properties(viewer_test_gui PROPERTIES LABELS viewer SKIP_RETURN_CODE 77 TIMEOUT 120)
    # Never both at once: two xvfb-run -a started together can pick the same
    # display number, and the first to finish takes the other's X server
    # down with it ("bad X server connection" in the middle of a test).
    set_tests_properties(viewer_test_render viewer_test_gui PROPERTIES RESOURCE_LOCK xvfb_display)
    if(LIBQUAT_SANITIZE)
        # The X tests sanitized (the GUI in one process here, the binary's
        # renders and exports in viewer_test_render): ASan and UBSan check
        # everything, with two exceptions for code outside ours.
        # - strndup: strict_string_checks (the CI sets it) makes ASan check
        #   strlen(s) + 1 bytes of strndup's argument, which need not be
        #   NUL-terminated; libxkbcommon-x11 strndup()s X atom names straight
        #   out of xcb replies when QApplication connects, a correct call then
        #   reported as a heap overflow. intercept_strndup=0 drops the check
        #   of strndup alone; every other string check stays strict.
        # - leaks: every process that opens a GL context (this one, and
        #   quat-viewer's headless exports) ends with the same two 56-byte
        #   blocks reported, allocated by a library that is unloaded before
        #   LSan reports ("<unknown module>"), so no suppression by library
        #   name (tests/support/lsan.supp) can match them. Leak checking is
        #   off for these two tests only; the viewer's code is leak-checked
        #   by viewer_test_helpers and the other display-free viewer tests.
        set_tests_properties(viewer_test_gui viewer_test_render PROPERTIES
            ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::intercept_strndup=0:detect_leaks=0")
    endif()
endif()
