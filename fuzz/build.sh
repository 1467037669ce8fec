#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz_gltf, fuzz_3mf, fuzz_ply, fuzz_obj, fuzz_xyz, fuzz_surface_<ext>) in build-fuzz/
# with clang++-14, -fsanitize=fuzzer,address,undefined. Not part of the default build or of ctest.
#   fuzz/build.sh                 then e.g. fuzz/run.sh ply 300
# Environment: GRAINSHAPE_FUZZ_DIR (build-fuzz), GRAINSHAPE_FUZZ_JOBS (2).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${GRAINSHAPE_FUZZ_DIR:-build-fuzz}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
nice -n 19 cmake -S fuzz -B "$dir" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=None "${launcher[@]}"
nice -n 19 cmake --build "$dir" -j "${GRAINSHAPE_FUZZ_JOBS:-2}"
