#!/usr/bin/env bash
# Every test of the project, from nothing: formatting, lints, docs, the Rust tests, then the
# FMUs in fmpy (pinned, in a venv made here).
set -euo pipefail
cd "$(dirname "$0")/.."

# The `fmi` crate (an FMI importer the tests use) generates its bindings with bindgen: libclang.
if ! dpkg -s libclang-dev >/dev/null 2>&1; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev >/dev/null
fi

cargo fmt --all --check
cargo clippy --workspace --all-targets --locked -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked
cargo test --workspace --release --locked

# fmpy, pinned in tests/fmpy/requirements.txt.
python3 -m venv .venv
.venv/bin/pip install --quiet --disable-pip-version-check -r tests/fmpy/requirements.txt
cargo build --release --locked

# Portable FMUs (issue 11): the shipped library is linked against glibc 2.17's symbols by
# cargo-zigbuild (which the script installs with zig from PyPI); the FMUs fmpy runs are packaged
# with it, refusing anything not portable, and their linux64 binaries are checked (symbol
# versions <= GLIBC_2.17, only glibc's libraries and libgcc_s).
portable_start=$SECONDS
bash scripts/portable-fmu.sh
portable=target/x86_64-unknown-linux-gnu/release/libgannet_fmu.so
for n in 1 2 5; do
  target/release/gannet fmu --segments "$n" --out "target/fmu-test/n$n" \
    --library "$portable" --require-portable >/dev/null
done
target/release/gannet fmu --check target/fmu-test/n{1,2,5}/*.fmu
echo "portable FMU library: built, packaged and checked in $((SECONDS - portable_start)) s"
GANNET_BIN="$PWD/target/release/gannet" GANNET_FMU_DIR="$PWD/target/fmu-test" \
  .venv/bin/python -m pytest tests/fmpy -q -p no:cacheprovider
