#!/usr/bin/env bash
# Install what `gannet fmu --platforms` and the platform tests (tests/platforms.rs) need beyond
# Rust, on Debian or Ubuntu:
# - the Rust standard libraries of the four other targets (rustup, from static.rust-lang.org);
# - cargo-zigbuild and zig (pinned, from PyPI, into .venv-zig), which link the Linux and macOS
#   libraries;
# - mingw-w64 (links the Windows library, builds the Windows test host), gcc-aarch64-linux-gnu
#   with its C library (the ARM Linux test host), wine (runs the Windows host) and qemu-user
#   (runs the ARM one), with apt-get, as root or through sudo.
# Quick when everything is there already.
set -euo pipefail
cd "$(dirname "$0")/.."

targets=(x86_64-pc-windows-gnu aarch64-unknown-linux-gnu x86_64-apple-darwin aarch64-apple-darwin)
installed=$(rustup target list --installed)
for t in "${targets[@]}"; do
  grep -qx "$t" <<<"$installed" || rustup target add "$t"
done

if [ ! -x .venv-zig/bin/cargo-zigbuild ] || ! .venv-zig/bin/python -c 'import ziglang' 2>/dev/null; then
  python3 -m venv .venv-zig
  .venv-zig/bin/pip install --quiet --disable-pip-version-check \
    ziglang==0.17.0 cargo-zigbuild==0.24.0
fi

commands=(x86_64-w64-mingw32-gcc aarch64-linux-gnu-gcc wine qemu-aarch64)
packages=(gcc-mingw-w64-x86-64 gcc-aarch64-linux-gnu libc6-dev-arm64-cross wine wine64 qemu-user)
missing=0
for c in "${commands[@]}"; do command -v "$c" >/dev/null 2>&1 || missing=1; done
[ -d /usr/aarch64-linux-gnu/lib ] || missing=1
if ((missing)); then
  if [[ $(id -u) -eq 0 ]]; then
    as_root=()
  elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    echo "scripts/install-cross.sh: needs apt-get as root (or sudo) for: ${packages[*]}" >&2
    exit 1
  fi
  echo "scripts/install-cross.sh: installing ${packages[*]} with apt-get" >&2
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
    --no-install-recommends "${packages[@]}" >/dev/null
fi
