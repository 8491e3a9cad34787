# The fuzz targets, each in two builds:
# - with TEXMAP_FUZZ (clang, build-fuzz/): a libFuzzer binary, and a ctest <Name>Fuzz.Run (label
#   fuzz) that fuzzes for TEXMAP_FUZZ_SECONDS;
# - otherwise (g++, with or without TEXMAP_SANITIZE): a replay binary, the same entry point behind
#   a plain main() (replay_main.cpp).
# In both, every committed input (corpus/<target>/, crashes/<target>/, and the seeds) is its own
# ctest test <Name>FuzzReplay.*, label cpu, so that a reproducer stays a test.
#   scene: the scene loader (parseScene), seeded with the example scenes;
#   gltf:  the glTF loader (parseGltfModel, from memory, no file access), seeded with
#          self-contained copies of the valid sample models;
#   cli:   the command line's parser (tools/texmap/cli.cpp parseArgs) and its --set overrides,
#          seeded with every texmap command of README.md (tools/cli_fuzz_seeds.py).
set(TEXMAP_FUZZ_SECONDS 60 CACHE STRING "How long each <Name>Fuzz.Run fuzzes (libFuzzer -max_total_time)")

# OpenImageIO's per-thread error string is never freed: tests/lsan.supp says why.
set(fuzz_lsan_options "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")

# texmap_fuzz_target(NAME SOURCE WORKING_DIR INPUTS dirs... [DICT file] [SOURCES more.cpp...])
function(texmap_fuzz_target name source working_dir)
  cmake_parse_arguments(F "" "DICT" "INPUTS;SOURCES" ${ARGN})
  string(SUBSTRING ${name} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${name} 1 -1 rest)
  set(test_name "${first}${rest}")
  if(TEXMAP_FUZZ)
    add_executable(texmap_${name}_fuzz ${source} ${F_SOURCES})
    target_link_libraries(texmap_${name}_fuzz PRIVATE texmap_core texmap_warnings)
    target_link_options(texmap_${name}_fuzz PRIVATE -fsanitize=fuzzer)
    set(replay_command texmap_${name}_fuzz)
    # libFuzzer writes new inputs only to its first corpus folder and crash files only to the
    # artifact prefix: both are in the build folder. The committed folders are only read.
    set(out ${CMAKE_BINARY_DIR}/fuzz/${name})
    file(MAKE_DIRECTORY ${out}/corpus ${out}/artifacts)
    set(dict_option "")
    if(F_DICT)
      set(dict_option -dict=${F_DICT})
    endif()
    add_test(NAME ${test_name}Fuzz.Run
             COMMAND texmap_${name}_fuzz -max_total_time=${TEXMAP_FUZZ_SECONDS} -timeout=10
                     -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 ${dict_option}
                     -artifact_prefix=${out}/artifacts/ ${out}/corpus ${F_INPUTS}
             WORKING_DIRECTORY ${working_dir})
    math(EXPR fuzz_timeout "${TEXMAP_FUZZ_SECONDS} + 120")
    set_tests_properties(${test_name}Fuzz.Run PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout}
                         ENVIRONMENT "${fuzz_lsan_options}")
  else()
    add_executable(texmap_${name}_fuzz_replay ${source} ${F_SOURCES} replay_main.cpp)
    target_link_libraries(texmap_${name}_fuzz_replay PRIVATE texmap_core texmap_warnings)
    set(replay_command texmap_${name}_fuzz_replay)
  endif()
  foreach(dir ${F_INPUTS})
    file(GLOB inputs CONFIGURE_DEPENDS ${dir}/*)
    list(FILTER inputs EXCLUDE REGEX "/(README[^/]*|\\.[^/]*)$")
    get_filename_component(folder ${dir} NAME)
    get_filename_component(parent ${dir} DIRECTORY)
    get_filename_component(parent ${parent} NAME)
    foreach(input ${inputs})
      if(IS_DIRECTORY ${input})
        continue()
      endif()
      get_filename_component(file ${input} NAME)
      set(replay ${test_name}FuzzReplay.${parent}/${folder}/${file})
      add_test(NAME ${replay} COMMAND ${replay_command} ${input} WORKING_DIRECTORY ${working_dir})
      set_tests_properties(${replay} PROPERTIES LABELS cpu ENVIRONMENT "${fuzz_lsan_options}")
    endforeach()
  endforeach()
endfunction()

# The scene loader resolves image paths against the scene's folder; "fuzz.json" has none, so the
# working directory stands in: the example scenes' "../textures/..." then exist (the loader only
# stats them).
texmap_fuzz_target(scene scene_loader_fuzz.cpp ${PROJECT_SOURCE_DIR}/assets/scenes
                   DICT ${CMAKE_CURRENT_SOURCE_DIR}/scene.dict
                   INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene
                          ${CMAKE_CURRENT_SOURCE_DIR}/crashes/scene
                          ${PROJECT_SOURCE_DIR}/assets/scenes)
texmap_fuzz_target(gltf gltf_loader_fuzz.cpp ${CMAKE_CURRENT_SOURCE_DIR}
                   INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/gltf)
# The command line: the parser's files only (cli.cpp, view_options.cpp, the render path's names),
# linked with texmap_core and no Vulkan loader, so parsing cannot touch a device. The working
# directory has the example scenes that the --set overrides are applied to.
texmap_fuzz_target(cli cli_args_fuzz.cpp ${PROJECT_SOURCE_DIR}/assets/scenes
                   DICT ${CMAKE_CURRENT_SOURCE_DIR}/cli.dict
                   INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/cli ${CMAKE_CURRENT_SOURCE_DIR}/crashes/cli
                   SOURCES ${PROJECT_SOURCE_DIR}/tools/texmap/cli.cpp
                           ${PROJECT_SOURCE_DIR}/tools/texmap/view_options.cpp
                           ${PROJECT_SOURCE_DIR}/engine/gpu/render_path.cpp)
# The committed seeds are the README's commands: a command added to the README needs its seed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME CliFuzzSeeds.MatchTheReadme
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/cli_fuzz_seeds.py --check)
  set_tests_properties(CliFuzzSeeds.MatchTheReadme PROPERTIES LABELS cpu)
endif()
