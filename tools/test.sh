#!/usr/bin/env bash
# README command 2: set up if needed, then run the whole suite in three stages:
#   release   the ctest suite in build/ (Release; validation layer on);
#   sanitize  build-sanitize/ (Release flags plus ASan and UBSan, TEXMAP_SANITIZE): the tests listed
#             below, with zero sanitizer reports allowed;
#   slurm     the report's Slurm array run (ctest label slurm, tests/slurm): a one-node Slurm on
#             localhost runs tools/slurm/report.sbatch and its dependent merge; prints the run's
#             wall time and result (skipped, with the reason, where the daemons cannot run);
#   fuzz      build-fuzz/ (clang, libFuzzer, TEXMAP_FUZZ): the scene loader, the glTF loader and
#             the command line fuzzed for TEXMAP_FUZZ_SECONDS (60) each, plus the replay of every
#             committed fuzz input.
#   tools/test.sh                    all four stages
#   tools/test.sh [ctest options...] the release stage only, with those options (e.g. -R Cli)
# TEXMAP_TEST_STAGES="release slurm sanitize fuzz" picks stages explicitly.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

if [ $# -gt 0 ]; then default_stages="release"; else default_stages="release slurm sanitize fuzz"; fi
stages=" ${TEXMAP_TEST_STAGES:-$default_stages} "
jobs="$(nproc)"

stage_time() { echo "texmap: $1 stage took $((SECONDS - $2)) s"; }

if [[ "$stages" == *" release "* ]]; then
  start=$SECONDS
  # The slurm label runs in its own stage when there is one (its daemons want the machine quiet).
  release_exclude=()
  if [[ "$stages" == *" slurm "* ]]; then release_exclude=(-LE slurm); fi
  ctest --test-dir "$TEXMAP_BUILD" --output-on-failure -j"$jobs" "${release_exclude[@]}" "$@"
  stage_time release "$start"
fi

if [[ "$stages" == *" slurm "* ]]; then
  start=$SECONDS
  # Verbose: the test's own lines say the Slurm run's wall time and result, or why it was skipped.
  ctest --test-dir "$TEXMAP_BUILD" --output-on-failure -V -L slurm
  stage_time slurm "$start"
fi

if [[ "$stages" == *" sanitize "* ]]; then
  start=$SECONDS
  sanitize_build="$TEXMAP_ROOT/build-sanitize"
  # Only what the list below runs (not the viewer's tests): the sanitizer build is the slowest.
  TEXMAP_BUILD_TARGETS="texmap texmap_cpu_tests texmap_gpu_tests texmap_scene_fuzz_replay
    texmap_gltf_fuzz_replay texmap_cli_fuzz_replay texmap_report_tests" \
    texmap_configure_and_build "$sanitize_build" "Release, ASan + UBSan" -DCMAKE_BUILD_TYPE=Release \
    -DTEXMAP_SANITIZE=ON
  # Any report fails the process: UBSan halts (the build also says -fno-sanitize-recover), ASan
  # aborts, LeakSanitizer exits non-zero.
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  asan_options="abort_on_error=1:check_initialization_order=1"
  # The list, explicitly:
  # 1. label cpu, leak checking on: every unit test of engine/core and engine/reference (no
  #    Vulkan) and the replay of the committed fuzz inputs (SceneFuzzReplay.*).
  # 2. label gpu, leak checking off: the command line end to end, bad input included (Cli.*,
  #    which runs the sanitized texmap binary; GltfCli.*, every broken model of the corpus; the
  #    missing-layer checks ValidationRequired.*), on lavapipe. The GPU scene tests stay in the
  #    release stage: under ASan they would take the suite past its 20 minutes on 2 cores.
  #    Every process that opens the driver "leaks" 112 bytes: blocks that
  #    only the driver's globals point to, reported after the loader has unloaded it, so the
  #    stack is "<unknown module>". An LSan suppressions file cannot match that (it matches
  #    module, function and file names, and an unloaded module has none); preloading the
  #    driver makes the report go away, which shows what it is.
  # tests/lsan.supp: one allocation OpenImageIO never frees (its per-thread error string).
  ASAN_OPTIONS="$asan_options:detect_leaks=1" LSAN_OPTIONS="suppressions=$TEXMAP_ROOT/tests/lsan.supp" \
    ctest --test-dir "$sanitize_build" --output-on-failure -j"$jobs" -L cpu
  ASAN_OPTIONS="$asan_options:detect_leaks=0" \
    ctest --test-dir "$sanitize_build" --output-on-failure -j"$jobs" -L gpu \
    -R '^(Cli|GltfCli|ValidationRequired)\.'
  stage_time sanitize "$start"
fi

if [[ "$stages" == *" fuzz "* ]]; then
  start=$SECONDS
  fuzz_build="$TEXMAP_ROOT/build-fuzz"
  texmap_configure_and_build "$fuzz_build" "clang, libFuzzer + ASan + UBSan" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DTEXMAP_FUZZ=ON
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  # SceneFuzz.Run, GltfFuzz.Run and CliFuzz.Run (label fuzz) fuzz; the *FuzzReplay.* tests (label
  # cpu) replay each committed input. A crash leaves its input in build-fuzz/fuzz/<target>/artifacts/:
  # once fixed, commit it to tests/fuzz/crashes/<target>/ so that it stays a test.
  ctest --test-dir "$fuzz_build" --output-on-failure -j"$jobs"
  stage_time fuzz "$start"
fi
