#!/usr/bin/env bash
# Fuzzes every parser a user or a peer can feed (fuzzing::Target; README, "Reliability"):
# libFuzzer, coverage-guided, RUNS generated inputs per target (default 1,000,000), an input
# that runs over 1 s counts as a hang, 2 GB of memory at most. Not run by CI (it takes hours on
# 2 cores); CI replays the saved worst inputs in fuzzing/regressions/ instead.
#
#   tools/fuzz.sh [RUNS] [TARGET ...]
#
# Needs a nightly toolchain and `cargo install cargo-fuzz`. Seeds come from the committed
# files (examples/fuzz_seeds of the fuzzing crate); the corpus grows in fuzz/corpus/TARGET,
# crashes and hangs land in fuzz/artifacts/TARGET, and each target's last lines of libFuzzer
# output in fuzz/logs/TARGET.log. Prints one line per target: inputs run, time, result.
set -euo pipefail
cd "$(dirname "$0")/.."
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_LOCALHOST_ONLY=1
runs=${1:-1000000}
shift || true
targets=("$@")
# Default: every fuzz target (fuzz/fuzz_targets/NAME.rs, one per fuzzing::Target).
[ ${#targets[@]} -gt 0 ] || targets=($(cd fuzz/fuzz_targets && ls *.rs | sed 's/\.rs$//'))
command -v cargo-fuzz >/dev/null || { echo "needs cargo-fuzz: cargo install cargo-fuzz" >&2; exit 2; }
cargo run -q --release -p fuzzing --example fuzz_seeds -- fuzz/corpus
mkdir -p fuzz/logs
(cd fuzz && cargo +nightly fuzz build -s none -a)
failed=0
for t in "${targets[@]}"; do
    start=$(date +%s)
    log=fuzz/logs/$t.log
    mkdir -p "fuzz/artifacts/$t"
    dirs=("corpus/$t")
    [ -d "fuzzing/regressions/$t" ] && dirs+=("../fuzzing/regressions/$t")
    if (cd fuzz && cargo +nightly fuzz run -s none -a "$t" "${dirs[@]}" -- \
        -runs="$runs" -timeout=1 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
        -artifact_prefix="artifacts/$t/") >"$log" 2>&1; then
        result=ok
    else
        result="FAILED (see $log and fuzz/artifacts/$t)"
        failed=1
    fi
    done_runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "$t: $done_runs inputs in $(( $(date +%s) - start )) s, $result"
done
exit $failed
