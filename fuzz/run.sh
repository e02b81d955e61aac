#!/usr/bin/env bash
# Fuzzes the readers and the whole analysis with cargo-fuzz (libFuzzer), one target at
# a time: `fuzz/run.sh [TARGET…]`, each for FUZZ_SECONDS (600) seconds.
#
# Needs the nightly toolchain and cargo-fuzz (`cargo install cargo-fuzz`). The seeds in
# fuzz/seeds/TARGET are committed; the corpus that grows in fuzz/corpus/TARGET is not.
# A crash, a panic, a time-out (10 s for one input) or memory above 2 GiB stops the
# run and leaves its input in fuzz/artifacts/TARGET/.
set -euo pipefail
cd "$(dirname "$0")"
seconds=${FUZZ_SECONDS:-600}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(json svg dxf analysis)
for t in "${targets[@]}"; do
  case $t in
    analysis) max_len=2048 ;;
    *) max_len=8192 ;;
  esac
  mkdir -p "corpus/$t"
  cargo +nightly fuzz run "$t" "corpus/$t" "seeds/$t" -- \
    -max_total_time="$seconds" -timeout=10 -max_len="$max_len" -rss_limit_mb=2048 \
    -print_final_stats=1
done
