#!/usr/bin/env bash
# Every test of the project, from nothing: formatting, lints, docs, the Rust tests, then the
# FMUs in fmpy (pinned, in a venv made here).
set -euo pipefail
cd "$(dirname "$0")/.."

# What the tests need beyond Rust:
# - libclang-dev: the tests and the example that load the FMUs through the `fmi` crate (the
#   feature `fmi-import`) build its bindings with bindgen, which loads libclang;
# - python3-venv: the FMUs are tested in fmpy, pinned in a venv (`python3 -m venv` needs
#   ensurepip, which Debian ships in python3-venv).
have_libclang() {
  [[ -n ${LIBCLANG_PATH:-} ]] && return 0 # the user's own libclang, as bindgen takes it
  if command -v dpkg >/dev/null 2>&1; then
    dpkg -s libclang-dev >/dev/null 2>&1
  else
    compgen -G '/usr/lib*/libclang*.so*' || compgen -G '/usr/lib*/*/libclang*.so*' ||
      compgen -G '/usr/local/lib*/libclang*.so*'
  fi >/dev/null
}
missing=()
have_libclang || missing+=(libclang-dev)
if ! python3 -c 'import ensurepip, venv' >/dev/null 2>&1; then
  missing+=(python3-venv)
fi
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    as_root=()
  elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    as_root=(none)
  fi
  if [[ ${as_root[0]:-} == none ]] || ! command -v apt-get >/dev/null 2>&1; then
    {
      echo "scripts/test.sh: missing ${missing[*]}, which cannot be installed here (that needs"
      echo "apt-get, as root or through sudo). Install it, then run this again:"
      for p in "${missing[@]}"; do
        case $p in
          libclang-dev) cat <<'EOF'
  libclang-dev  libclang, which bindgen loads to generate the `fmi` crate's bindings (the
                feature `fmi-import`: tests/fmi_crate.rs, examples/rapier_fmu.rs). Debian,
                Ubuntu: `apt-get install libclang-dev`; elsewhere your distribution's
                libclang, or set LIBCLANG_PATH to the folder that holds libclang.so.
EOF
            ;;
          python3-venv) cat <<'EOF'
  python3-venv  `python3 -m venv` (ensurepip), for the venv of pinned fmpy that tests the
                FMUs. Debian, Ubuntu: `apt-get install python3-venv`.
EOF
            ;;
        esac
      done
    } >&2
    exit 1
  fi
  echo "scripts/test.sh: installing ${missing[*]} with apt-get${as_root:+ (${as_root[*]})}" >&2
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# --- FMUs for other platforms (issue 17) -------------------------------------------------------
# tests/platforms.rs cross-builds the FMU library for Windows, macOS and ARM Linux and runs the
# Windows one under wine and the ARM one under qemu-user; scripts/install-cross.sh installs what
# that needs (Rust targets, cargo-zigbuild and zig from PyPI, mingw-w64, gcc-aarch64-linux-gnu,
# wine, qemu-user), before the Rust tests.
cross_start=$SECONDS
bash scripts/install-cross.sh
echo "cross tools: installed or found in $((SECONDS - cross_start)) s"
# --- end of issue 17's first block -------------------------------------------------------------

# One feature set for the lints, the docs, the tests and fmpy, so that they share one build
# (the feature `fmi-import` changes the features of shared dependencies, and with them every
# crate built on those).
features=(--features gannet/fmi-import)

cargo fmt --all --check
cargo clippy --workspace --all-targets --locked "${features[@]}" -- -D warnings
# Without the feature too: what a clone without libclang builds (every example but rapier_fmu).
cargo clippy --workspace --all-targets --locked -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked "${features[@]}"
cargo test --workspace --release --locked "${features[@]}"

# --- Fuzzing (issue 18) ------------------------------------------------------------------------
# The tests above replayed every fuzz target's seeds and regressions on stable
# (fuzz/tests/replay.rs). Where the dated nightly and cargo-fuzz can be had, each target also
# runs briefly under libFuzzer (10 s each), failing on a crash, a leak, a hang or memory past its
# bound; docs/reliability.md has the long runs.
fuzz_start=$SECONDS
fuzz_log=target/fuzz-brief.log
fuzz_install_log=target/fuzz-install.log
if command -v rustup >/dev/null 2>&1 && bash scripts/fuzz.sh install >"$fuzz_install_log" 2>&1; then
  # A fixed seed: the same change fuzzes the same inputs, so a finding can be repeated.
  if ! FUZZ_BUILD=dev FUZZ_FLAGS=-seed=1 bash scripts/fuzz.sh all 10 >"$fuzz_log" 2>&1; then
    tail -n 40 "$fuzz_log" >&2
    echo "fuzzing: a target failed (its input is in fuzz/libfuzzer/artifacts/); log: $fuzz_log" >&2
    exit 1
  fi
  echo "fuzzing: every target 10 s under libFuzzer, no finding; built and run in $((SECONDS - fuzz_start)) s"
else
  echo "fuzzing: no nightly toolchain or cargo-fuzz here (why: $fuzz_install_log); the fuzz corpora were replayed on stable only"
fi
# --- end of the fuzzing block ------------------------------------------------------------------

# fmpy, pinned in tests/fmpy/requirements.txt (numpy, matplotlib for examples/fmpy_drop.py,
# pytest).
python3 -m venv .venv
.venv/bin/pip install --quiet --disable-pip-version-check -r tests/fmpy/requirements.txt

# The binary the Rust tests just ran (cargo test builds it for tests/cli.rs, in this profile
# and with these features): no second build.
target_dir=$(cargo metadata --format-version 1 --no-deps --locked |
  python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')
gannet="$target_dir/release/gannet"

# Portable FMUs (issue 11): the shipped library is linked against glibc 2.17's symbols by
# cargo-zigbuild (which the script installs with zig from PyPI); the FMUs fmpy runs are packaged
# with it, refusing anything not portable, and their binaries are checked (symbol versions
# <= GLIBC_2.17, only glibc's libraries and libgcc_s).
portable_start=$SECONDS
bash scripts/portable-fmu.sh
portable="$target_dir/x86_64-unknown-linux-gnu/release/libgannet_fmu.so"
for n in 1 2 5; do
  "$gannet" fmu --segments "$n" --out "$target_dir/fmu-test/n$n" \
    --library "$portable" --require-portable >/dev/null
  "$gannet" fmu --fmi-version 3 --segments "$n" --out "$target_dir/fmu-test/fmi3/n$n" \
    --library "$portable" --require-portable >/dev/null
done
# SegmentedProjectile packaged from scenario files (tests/fmpy/test_scenario.py).
scenarios=(neck neck_design)
for s in "${scenarios[@]}"; do
  "$gannet" fmu --scenario "examples/$s.toml" --out "$target_dir/fmu-test/scenario/$s" \
    --library "$portable" --require-portable >/dev/null
  "$gannet" fmu --fmi-version 3 --scenario "examples/$s.toml" \
    --out "$target_dir/fmu-test/fmi3/scenario/$s" --library "$portable" --require-portable >/dev/null
done
"$gannet" fmu --check "$target_dir"/fmu-test/n{1,2,5}/*.fmu "$target_dir"/fmu-test/fmi3/n{1,2,5}/*.fmu \
  "$target_dir"/fmu-test/scenario/*/*.fmu "$target_dir"/fmu-test/fmi3/scenario/*/*.fmu
echo "portable FMU library: built, packaged and checked in $((SECONDS - portable_start)) s"

# --- FMUs for other platforms (issue 17), for tests/fmpy/test_platforms.py ---------------------
# The libraries are the ones tests/platforms.rs built (cargo finds them up to date).
platforms_start=$SECONDS
for v in 2 3; do
  "$gannet" fmu --platforms all --fmi-version "$v" --out "$target_dir/fmu-test/platforms/fmi$v" >/dev/null
done
"$gannet" fmu --check "$target_dir"/fmu-test/platforms/fmi{2,3}/*.fmu
echo "FMUs of every platform: packaged and checked in $((SECONDS - platforms_start)) s"
# --- end of issue 17's second block ------------------------------------------------------------
GANNET_BIN="$gannet" GANNET_FMU_DIR="$target_dir/fmu-test" \
  .venv/bin/python -m pytest tests/fmpy -q -p no:cacheprovider

# The Python package (issue 19), apart from the FMUs above: the abi3 wheel built from python/ by
# maturin (the build requirement pip fetches from PyPI) into the same venv, with the features of
# the Rust build above so that cargo reuses its artifacts, then its tests against the CLI binary.
python_start=$SECONDS
MATURIN_PEP517_ARGS="${features[*]}" .venv/bin/pip install --quiet --disable-pip-version-check \
  -r tests/python/requirements.txt ./python
echo "python package: wheel built and installed in $((SECONDS - python_start)) s"
GANNET_BIN="$gannet" .venv/bin/python -m pytest tests/python -q -p no:cacheprovider
echo "python package: built, installed and tested in $((SECONDS - python_start)) s"
