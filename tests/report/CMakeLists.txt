# The report's truth and its resolution rule (issue 26), without Vulkan: the report's sources that
# need no GPU (tools/texmap/report_*.cpp) built with their tests.
add_executable(texmap_report_tests truth_test.cpp
               ${PROJECT_SOURCE_DIR}/tools/texmap/atomic_file.cpp
               ${PROJECT_SOURCE_DIR}/tools/texmap/report_error.cpp
               ${PROJECT_SOURCE_DIR}/tools/texmap/report_knobs.cpp
               ${PROJECT_SOURCE_DIR}/tools/texmap/report_output.cpp
               ${PROJECT_SOURCE_DIR}/tools/texmap/report_plan.cpp
               ${PROJECT_SOURCE_DIR}/tools/texmap/report_reference.cpp)
target_include_directories(texmap_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/texmap)
target_link_libraries(texmap_report_tests PRIVATE texmap_reference GTest::gtest_main texmap_warnings)
target_compile_definitions(texmap_report_tests PRIVATE TEXMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(texmap_report_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)
