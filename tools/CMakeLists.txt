file(GLOB TEXMAP_CLI_SOURCES CONFIGURE_DEPENDS texmap/*.cpp)
add_executable(texmap ${TEXMAP_CLI_SOURCES})
target_link_libraries(texmap PRIVATE texmap_engine texmap_reference OpenImageIO::OpenImageIO texmap_warnings)
set_target_properties(texmap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
