#!/usr/bin/env bash
# Build the portable FMU library: libgannet_fmu.so linked against glibc 2.17's symbols, so that
# the FMUs load on x86_64 Linux with glibc >= 2.17 (RHEL 7, Ubuntu 16.04 and later). It is
# linked by zig through cargo-zigbuild; when they are not on PATH, both are installed (pinned,
# from PyPI) into .venv-zig. `gannet fmu` ships the result when it finds it:
#   ${CARGO_TARGET_DIR:-target}/x86_64-unknown-linux-gnu/release/libgannet_fmu.so
# Extra arguments go to cargo (e.g. --offline).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v cargo-zigbuild >/dev/null 2>&1 ||
  ! { command -v zig >/dev/null 2>&1 || python3 -c 'import ziglang' >/dev/null 2>&1; }; then
  if [ ! -x .venv-zig/bin/cargo-zigbuild ] || ! .venv-zig/bin/python -c 'import ziglang' 2>/dev/null; then
    python3 -m venv .venv-zig
    .venv-zig/bin/pip install --quiet --disable-pip-version-check \
      ziglang==0.17.0 cargo-zigbuild==0.24.0
  fi
  export PATH="$PWD/.venv-zig/bin:$PATH"
fi

cargo zigbuild --release --locked -p gannet-fmu --target x86_64-unknown-linux-gnu.2.17 "$@"
echo "${CARGO_TARGET_DIR:-target}/x86_64-unknown-linux-gnu/release/libgannet_fmu.so"
