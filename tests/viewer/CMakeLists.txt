# The viewer and hot reload end to end: texmap view under a virtual X server (xvfb-run), and
# texmap render --watch; the viewer's orbit camera and toggles; texmap render --wireframe. Label
# "viewer": the release stage runs them; the sanitizer stage (labels cpu and gpu) does not. One X
# server at a time (RESOURCE_LOCK): two concurrent `xvfb-run -a` can race for the same display
# number.
file(GLOB TEXMAP_VIEWER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(texmap_viewer_tests ${TEXMAP_VIEWER_TESTS}
               ${PROJECT_SOURCE_DIR}/tools/texmap/view_camera.cpp
               ${PROJECT_SOURCE_DIR}/tools/texmap/view_toggles.cpp)
target_include_directories(texmap_viewer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tools/texmap)
target_link_libraries(texmap_viewer_tests PRIVATE texmap_engine texmap_reference
                      OpenImageIO::OpenImageIO GTest::gtest_main texmap_warnings)
target_compile_definitions(texmap_viewer_tests PRIVATE TEXMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TEXMAP_BINARY_DIR="${PROJECT_BINARY_DIR}"
                           TEXMAP_EXECUTABLE="$<TARGET_FILE:texmap>")
add_dependencies(texmap_viewer_tests texmap)
gtest_discover_tests(texmap_viewer_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS viewer RESOURCE_LOCK xserver TIMEOUT 900
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
                     ENVIRONMENT "TEXMAP_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache")
