find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests that need no Vulkan: core and reference.
file(GLOB TEXMAP_CPU_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/core/*_test.cpp
     ${PROJECT_SOURCE_DIR}/engine/reference/*_test.cpp)
add_executable(texmap_cpu_tests ${TEXMAP_CPU_TESTS})
target_link_libraries(texmap_cpu_tests PRIVATE texmap_reference OpenImageIO::OpenImageIO GTest::gtest_main texmap_warnings)
target_compile_definitions(texmap_cpu_tests PRIVATE TEXMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(texmap_cpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

# GPU tests (lavapipe by default) and command-line tests. Every one runs with the validation layer
# when it is installed, and fails on any message from it.
file(GLOB TEXMAP_GPU_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/gpu/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(texmap_gpu_tests ${TEXMAP_GPU_TESTS})
target_include_directories(texmap_gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texmap_gpu_tests PRIVATE texmap_engine texmap_reference OpenImageIO::OpenImageIO
                      GTest::gtest_main texmap_warnings)
target_compile_definitions(texmap_gpu_tests PRIVATE TEXMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TEXMAP_BINARY_DIR="${PROJECT_BINARY_DIR}" TEXMAP_EXECUTABLE="$<TARGET_FILE:texmap>")
add_dependencies(texmap_gpu_tests texmap)
# Keep the tests' SPIR-V cache inside the build tree.
gtest_discover_tests(texmap_gpu_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS gpu ENVIRONMENT "TEXMAP_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache")
# The report's truth and resolution rule, CPU only (tests/report/CMakeLists.txt).
add_subdirectory(report)
# The scene loader fuzz target and its replay tests (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
# The viewer and hot reload end to end, under a virtual X server (tests/viewer/CMakeLists.txt).
add_subdirectory(viewer)
# The report's Slurm array run on a one-node Slurm on localhost (tests/slurm/CMakeLists.txt).
add_subdirectory(slurm)

# Validation required: without VK_LAYER_KHRONOS_validation (an empty layer path) the GPU tests and
# a capture stop with a message naming the Debian package, instead of passing with "zero messages"
# from a layer that never ran.
set(TEXMAP_NO_LAYERS_DIR ${CMAKE_CURRENT_BINARY_DIR}/no-layers)
file(MAKE_DIRECTORY ${TEXMAP_NO_LAYERS_DIR})
add_test(NAME ValidationRequired.GpuTestsStopWithoutTheLayer
         COMMAND texmap_gpu_tests --gtest_filter=LeaveOut.LeftOutListsTheFeaturesTheSceneDoesNotNeed)
add_test(NAME ValidationRequired.CaptureStopsWithoutTheLayer
         COMMAND texmap render ${PROJECT_SOURCE_DIR}/assets/scenes/stripes_hard.json --size 16x16
                 --out ${TEXMAP_NO_LAYERS_DIR}/never.png)
set_tests_properties(ValidationRequired.GpuTestsStopWithoutTheLayer
                     ValidationRequired.CaptureStopsWithoutTheLayer PROPERTIES
                     LABELS gpu ENVIRONMENT "VK_LAYER_PATH=${TEXMAP_NO_LAYERS_DIR}"
                     PASS_REGULAR_EXPRESSION "VK_LAYER_KHRONOS_validation is not installed.*vulkan-validationlayers")
