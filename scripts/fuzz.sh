#!/usr/bin/env bash
# Run the fuzz targets under libFuzzer (cargo-fuzz, nightly): scripts/fuzz.sh [TARGET|all] [SECONDS]
#
#   scripts/fuzz.sh install          the dated nightly and cargo-fuzz 0.13.1, once
#   scripts/fuzz.sh                  every target for 60 s each
#   scripts/fuzz.sh fmi2_calls 600   one target for 10 minutes
#   FUZZ_RUNS=1000000 scripts/fuzz.sh scenario 1200
#                                    stop at 10^6 inputs or 20 minutes, whichever comes first
#
# Each target starts from its checked-in seeds (fuzz/corpus/TARGET), the inputs that once
# failed (fuzz/regressions/TARGET) and, for the TOML readers, examples/; what it finds new is
# kept in target/fuzz-corpus/TARGET (not committed). A crash, a leak, a hang past -timeout or
# memory past -rss_limit_mb ends the run with the input in fuzz/libfuzzer/artifacts/TARGET/ and
# this script fails. Extra libFuzzer flags: FUZZ_FLAGS="-jobs=2 ..."; FUZZ_BUILD=dev builds
# without optimisation (faster to build, slower to run). Needs the nightly below and
# cargo-fuzz (`scripts/fuzz.sh install`). See docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."

# The nightly the targets are built with: a dated one, so that a new nightly cannot break the
# build or change what a seed reaches between two runs (FUZZ_TOOLCHAIN=nightly for the latest).
toolchain=${FUZZ_TOOLCHAIN:-nightly-2026-11-11}
if [[ ${1:-} == install ]]; then
  rustup toolchain install "$toolchain" --profile minimal
  cargo +"$toolchain" fuzz --version 2>/dev/null | grep -qx 'cargo-fuzz 0.13.1' ||
    cargo install cargo-fuzz --version 0.13.1 --locked
  exit 0
fi

targets=(scenario sweep cli experiment record_csv record_mat fmu_state fmi2_calls fmi3_calls)
which=${1:-all}
seconds=${2:-60}
if [[ $which != all ]]; then
  [[ " ${targets[*]} " == *" $which "* ]] || {
    echo "scripts/fuzz.sh: no target $which (allowed: install, all, ${targets[*]})" >&2
    exit 2
  }
  targets=("$which")
fi

# Absolute paths: the cli harness works in a scratch folder of its own.
root=$PWD
fuzz_dir=$root/fuzz/libfuzzer
# The example scenario, sweep and experiment files as seeds of the TOML readers (only the TOML
# files: the largest seed sets libFuzzer's longest input).
examples=$root/target/fuzz-seeds/examples
mkdir -p "$examples"
cp examples/*.toml "$examples/"
# One build of every target first, with the sanitizer and debug assertions on: optimised, or
# with FUZZ_BUILD=dev unoptimised (quicker to build, each input slower to run: what the brief
# run of scripts/test.sh uses).
profile=(-O)
[[ ${FUZZ_BUILD:-} == dev ]] && profile=(--dev)
cargo +"$toolchain" fuzz build "${profile[@]}" --fuzz-dir "$fuzz_dir"

for t in "${targets[@]}"; do
  work=$root/target/fuzz-corpus/$t
  mkdir -p "$work" "$fuzz_dir/artifacts/$t" "$root/fuzz/regressions/$t"
  seeds=("$root/fuzz/corpus/$t" "$root/fuzz/regressions/$t")
  dict=()
  case $t in
    scenario | sweep | experiment) seeds+=("$examples") dict=(-dict="$fuzz_dir/toml.dict") ;;
    cli) dict=(-dict="$fuzz_dir/cli.dict") ;;
  esac
  limits=(-rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=60)
  runs=()
  [[ -n ${FUZZ_RUNS:-} ]] && runs=(-runs="$FUZZ_RUNS")
  echo "fuzz $t: ${seconds} s${FUZZ_RUNS:+ or $FUZZ_RUNS inputs}" >&2
  # stdin from /dev/null: an input naming /dev/stdin reads nothing rather than waiting.
  # shellcheck disable=SC2086
  cargo +"$toolchain" fuzz run "${profile[@]}" --fuzz-dir "$fuzz_dir" "$t" "$work" "${seeds[@]}" -- \
    -max_total_time="$seconds" "${runs[@]}" "${limits[@]}" "${dict[@]}" \
    -artifact_prefix="$fuzz_dir/artifacts/$t/" -print_final_stats=1 ${FUZZ_FLAGS:-} </dev/null
done
