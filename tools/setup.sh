#!/usr/bin/env bash
# Installs the Debian 12 packages texmap needs (only the missing ones; silent when all are there),
# then configures (Release) and builds in build/. Sourced by tools/render.sh and tools/test.sh.
set -euo pipefail

TEXMAP_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TEXMAP_BUILD="${TEXMAP_BUILD:-$TEXMAP_ROOT/build}"

# Reasons for the packages beyond the fixed list are in README.md, "Dependencies".
TEXMAP_PACKAGES=(
  cmake g++ make
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers
  glslang-dev glslang-tools spirv-tools
  libglm-dev libglfw3-dev libopenimageio-dev openimageio-tools libtinygltf-dev
  nlohmann-json3-dev libgtest-dev xvfb python3-matplotlib libimgui-dev pkg-config
  clang libclang-rt-14-dev
  slurm-wlm munge
)

# The packages that are not installed, from one dpkg-query call (one process per package took
# seconds on a loaded 2-core machine; README command 1 should take under one second warm).
texmap_missing_packages() {
  local -A installed=()
  local name status p
  while read -r name status; do
    [ "$status" = "ii" ] && installed["${name%%:*}"]=1
  done < <(dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' "${TEXMAP_PACKAGES[@]}" 2>/dev/null)
  for p in "${TEXMAP_PACKAGES[@]}"; do
    [ -n "${installed[$p]:-}" ] || echo "$p"
  done
}

# Stamp of the last check that found every package: dpkg's status file changes with every
# install and removal, so while it is older than the stamp nothing needs to be checked again.
TEXMAP_PACKAGES_STAMP="$TEXMAP_BUILD/.texmap-packages-ok"

texmap_install_packages() {
  local dpkg_status=/var/lib/dpkg/status
  if [ -f "$TEXMAP_PACKAGES_STAMP" ] && [ "$TEXMAP_PACKAGES_STAMP" -nt "$dpkg_status" ] &&
     [ "$(cat "$TEXMAP_PACKAGES_STAMP")" = "${TEXMAP_PACKAGES[*]}" ]; then
    return 0
  fi
  local missing=()
  mapfile -t missing < <(texmap_missing_packages)
  if ((${#missing[@]} > 0)); then
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "texmap: installing Debian packages: ${missing[*]}"
    # A new machine has no package lists yet: update once before the first install.
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
  mkdir -p "$TEXMAP_BUILD"
  echo "${TEXMAP_PACKAGES[*]}" >"$TEXMAP_PACKAGES_STAMP"
}

# Whether DIR was built (all targets) after the last change to anything the build reads: the
# sources and CMake files (a new, renamed or deleted file changes its folder's time too) and the
# installed packages. Then the build step is skipped: `cmake --build` on an up-to-date tree
# re-globs and checks every dependency, which took seconds on a loaded 2-core machine.
texmap_build_is_current() {
  local stamp="$1/.texmap-built"
  [ -f "$stamp" ] && [ -f "$1/CMakeCache.txt" ] || return 1
  [ "$stamp" -nt /var/lib/dpkg/status ] || return 1
  [ -z "$(find "$TEXMAP_ROOT/CMakeLists.txt" "$TEXMAP_ROOT/engine" "$TEXMAP_ROOT/tools" \
    "$TEXMAP_ROOT/tests" -newer "$stamp" -print -quit 2>/dev/null)" ]
}

# texmap_configure_and_build DIR DESCRIPTION [cmake options...]: configures DIR once (quietly; the
# log is DIR/build.log), then builds it unless it is current (texmap_build_is_current). Used for
# build/ here and by tools/test.sh for its sanitizer and fuzz builds.
texmap_configure_and_build() {
  local dir="$1" what="$2" log="$1/build.log"
  shift 2
  # TEXMAP_BUILD_TARGETS (optional): only these targets (the sanitizer stage's); such a partial
  # build is never taken as current.
  if [ -z "${TEXMAP_BUILD_TARGETS:-}" ] && texmap_build_is_current "$dir"; then return 0; fi
  mkdir -p "$dir"
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    echo "texmap: configuring $dir ($what)"
    cmake -S "$TEXMAP_ROOT" -B "$dir" "$@" >"$log" 2>&1 || { cat "$log"; return 1; }
  fi
  local started="$dir/.texmap-build-started"
  touch "$started"  # a source saved during the build is newer than the stamp made from this
  # shellcheck disable=SC2086
  cmake --build "$dir" -j"$(nproc)" ${TEXMAP_BUILD_TARGETS:+--target $TEXMAP_BUILD_TARGETS} >"$log" 2>&1 || { cat "$log"; echo "texmap: build failed (log: $log)"; return 1; }
  if [ -z "${TEXMAP_BUILD_TARGETS:-}" ]; then mv "$started" "$dir/.texmap-built"; else rm -f "$started"; fi
}

texmap_build() {
  texmap_configure_and_build "$TEXMAP_BUILD" Release -DCMAKE_BUILD_TYPE=Release
}

texmap_install_packages
texmap_build
