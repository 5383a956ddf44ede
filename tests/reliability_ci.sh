#!/usr/bin/env bash
# The reliability checks CI runs (docs/reliability.md), kept to a few minutes:
# - each fuzz target for a fixed number of executions from the committed seeds (cargo fuzz,
#   nightly, AddressSanitizer); any crash, leak or contract violation fails the run;
# - the Rust tests of the C API of both standards (tests/c_api.rs, fmi3.rs, fmi3_threads.rs) under valgrind
#   memcheck: no error, no definite leak (the quickest of the valgrind runs; tests/full_scenarios.rs
#   is run by hand, see docs/reliability.md);
# - every kept fuzz input replayed by a release build (slow-* ones included).
# Installs what it needs (cargo-fuzz, valgrind) when missing. Without a nightly toolchain the fuzz
# part is skipped with a message (no toolchain can be fetched here).
# FUZZ_RUNS_SCALE multiplies the executions (default 1).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
scale="${FUZZ_RUNS_SCALE:-1}"
t0=$SECONDS

if ! command -v valgrind > /dev/null; then
  echo "installing valgrind"
  apt-get update -qq && apt-get install -y -qq valgrind > /dev/null
fi
# The C API of each standard: tests/c_api.rs (fmi2), tests/fmi3.rs and tests/fmi3_threads.rs (fmi3).
for test in c_api fmi3 fmi3_threads; do
  ts=$SECONDS
  cargo test --release --test "$test" --no-run 2>&1 | tail -1
  bin="$(cargo test --release --test "$test" --no-run --message-format=json 2>/dev/null \
    | grep -o "\"executable\":\"[^\"]*/$test-[^\"]*\"" | tail -1 | cut -d'"' -f4)"
  echo "valgrind memcheck: $bin"
  valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
    --show-leak-kinds=definite "$bin" --test-threads=1
  echo "valgrind memcheck of $test: no error, no definite leak ($((SECONDS - ts)) s)"
done
# Every kept fuzz input, slow-* ones too (the debug build of cargo test skips those).
ts=$SECONDS
cargo test --release --test fuzz_regressions --quiet
echo "fuzz regressions replayed by a release build: $((SECONDS - ts)) s"

if ! rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
  echo "no nightly toolchain: fuzz targets not run"
  exit 0
fi
if ! cargo fuzz --version > /dev/null 2>&1; then
  echo "installing cargo-fuzz"
  cargo install cargo-fuzz --locked --quiet
fi
cargo +nightly fuzz build --fuzz-dir tests/fuzz
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
bins="tests/fuzz/target/x86_64-unknown-linux-gnu/release"
for spec in calls:1000 calls3:2000 deserialize:2000 uri:20000; do
  target="${spec%%:*}"
  runs=$(( ${spec##*:} * scale ))
  mkdir -p "$work/$target"
  ts=$SECONDS
  corpora=("$work/$target" "tests/fuzz/seeds/$target")
  # A target with no kept regression input has no folder (git keeps no empty ones). Inputs
  # named slow-* take minutes under the sanitizer: the release replay below runs them.
  if [ -d "tests/fuzz/regressions/$target" ]; then
    mkdir -p "$work/regressions-$target"
    find "tests/fuzz/regressions/$target" -maxdepth 1 -type f ! -name 'slow-*' \
      -exec cp {} "$work/regressions-$target/" \;
    corpora+=("$work/regressions-$target")
  fi
  "$bins/$target" "${corpora[@]}" \
    -runs="$runs" -seed=1 -timeout=30 -rss_limit_mb=4096 -artifact_prefix="$work/" \
    -print_final_stats=1 2> "$work/$target.log" || {
    tail -60 "$work/$target.log"
    echo "fuzz target $target failed: the input is in the log above"
    exit 1
  }
  echo "fuzz $target: $(grep -o 'stat::number_of_executed_units: [0-9]*' "$work/$target.log" | grep -o '[0-9]*$') runs," \
    "$(grep -o 'cov: [0-9]*' "$work/$target.log" | tail -1), $((SECONDS - ts)) s"
done
echo "reliability checks passed in $((SECONDS - t0)) s"
