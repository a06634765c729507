#!/bin/sh
# run.sh [SECONDS] - builds the fuzz targets with clang (build dir
# build-fuzz, or $BGI_FUZZ_BUILD) and runs each once for SECONDS (default
# 60), two at a time; fails on any finding. .ci/run calls it; tests/fuzz/README.md says
# how to run one target for longer.
set -eu
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=${BGI_FUZZ_BUILD:-build-fuzz}
if [ ! -f "$build/build.ninja" ]; then
    CC=clang meson setup "$build" -Dwerror=true -Dfuzz=enabled \
        -Db_sanitize=address,undefined -Db_lundef=false -Dqemu_tests=disabled
fi
# only the targets and what they link, not the whole project a second time
targets=$(meson introspect "$build" --targets |
    python3 -c 'import json,sys; print(" ".join(t["name"] for t in json.load(sys.stdin) if t["name"].startswith("fuzz-")))')
# shellcheck disable=SC2086
meson compile -C "$build" $targets
# two targets at a time (each is one process; BGI_FUZZ_JOBS to change it)
BGI_FUZZ_SECONDS=$seconds meson test -C "$build" --no-rebuild --suite fuzz --print-errorlogs \
    --num-processes "${BGI_FUZZ_JOBS:-2}"
