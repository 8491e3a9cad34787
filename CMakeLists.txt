cmake_minimum_required(VERSION 3.25)
project(texmap LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TEXMAP_BUILD_TESTS "Build the ctest suite" ${PROJECT_IS_TOP_LEVEL})

# All dependencies come from Debian 12 packages (see README, "Dependencies").
find_package(Threads REQUIRED)  # glslang 12's config uses Threads::Threads without finding it
find_package(Vulkan REQUIRED)
find_package(glslang REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(nlohmann_json REQUIRED)

# Debian's OpenImageIO 2.4 config lists /usr/include/opencv4 as an include directory of
# OpenImageIO::OpenImageIO; OpenCV is not needed, so drop the entry instead of installing it.
foreach(oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${oiio_target})
    get_target_property(oiio_includes ${oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    if(oiio_includes)
      list(FILTER oiio_includes EXCLUDE REGEX "opencv4")
      set_target_properties(${oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${oiio_includes}")
    endif()
  endif()
endforeach()

add_library(texmap_warnings INTERFACE)
target_compile_options(texmap_warnings INTERFACE -Wall -Wextra -Wshadow -Wno-missing-field-initializers)

add_subdirectory(engine)
add_subdirectory(tools)
if(TEXMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
