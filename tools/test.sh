#!/usr/bin/env bash
# README command 2: set up if needed, then run the whole ctest suite (validation layer on).
#   tools/test.sh [ctest options...]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
exec ctest --test-dir "$TEXMAP_BUILD" --output-on-failure -j"$(nproc)" "$@"
