#!/usr/bin/env bash
# tools/ab_runner.sh OLD NEW SCENARIO [N] [runner flags...]: whole runs of one scenario by two
# builds of the runner (e.g. a worktree of an older commit and this one), interleaved N times
# (default 10) so that both see the same machine; prints each run time and the medians.
#   git worktree add /tmp/old <commit> && (cd /tmp/old && cargo build --release --workspace &&
#       target/release/build-fmu --no-cargo)
#   tools/ab_runner.sh /tmp/old/target/release/origami-robot target/release/origami-robot \
#       scenario.toml 10 --cs
# Each runner loads the FMU of its own tree (target/fmu/OrigamiRobot.fmu) unless the scenario
# names one; the time is the runner's own "run time" (the integration, no files written).
set -euo pipefail
old="$1" new="$2" scenario="$3" n="${4:-10}"
shift $(( $# < 4 ? $# : 4 ))
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
one() {
    local runner="$1"
    shift
    "$runner" run "$scenario" --no-build --summary-only --summary "$out/s.json" "$@" |
        awk '/run time/ {print $4}'
}
for i in $(seq 1 "$n"); do
    echo "old $(one "$old" "$@")"
    echo "new $(one "$new" "$@")"
done | tee "$out/times"
for who in old new; do
    awk -v w="$who" '$1 == w {print $2}' "$out/times" | sort -n |
        awk -v w="$who" '{a[NR] = $1} END {printf "%s median %s s (%d runs)\n", w, a[int((NR + 1) / 2)], NR}'
done
