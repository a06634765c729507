#!/bin/sh
# run-target.sh FUZZER CORPUS [MORE_SEEDS...]: one bounded libFuzzer run of a target
# (meson test --suite fuzz). BGI_FUZZ_SECONDS (default 60) is the time;
# the seeds in CORPUS are read, never written: new inputs go to a scratch
# directory. Any finding (crash, sanitizer report, leak, an input slower
# than 10 s, more than 2 GB) fails the run, and the input that did it is
# kept in BGI_FUZZ_ARTIFACTS (default: the build's fuzz-artifacts/).
set -eu
fuzzer=$1
corpus=$2
shift 2
seconds=${BGI_FUZZ_SECONDS:-60}
name=$(basename "$fuzzer")
artifacts=${BGI_FUZZ_ARTIFACTS:-$(dirname "$fuzzer")/fuzz-artifacts}
mkdir -p "$artifacts"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
echo "$name: $seconds s from $(ls "$corpus" | wc -l) seeds in $corpus"
# -timeout: one input taking longer is a hang; -rss_limit_mb: a runaway allocation
status=0
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1} \
    "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$artifacts/$name-" \
        "$scratch" "$corpus" "$@" || status=$?
if [ "$status" -ne 0 ]; then
    echo "$name: FINDING (exit $status); the input is in $artifacts/" >&2
    echo "reproduce: $fuzzer $artifacts/$name-<crash-...>" >&2
    exit 1
fi
echo "$name: no finding in $seconds s"
