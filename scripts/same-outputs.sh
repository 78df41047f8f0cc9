#!/usr/bin/env bash
# Are the outputs of this checkout byte-identical to those of an earlier revision?
#
#   bash scripts/same-outputs.sh [REV]      (REV defaults to HEAD)
#
# A change that only moves code (a redesign, a refactor) must not change a single byte of what
# Gannet writes. This builds REV in a temporary worktree (its own target dir, kept between runs
# in target/same-outputs/), builds this checkout, runs the same commands with both binaries on
# this checkout's example files, and compares every file they write: `gannet paper`, `gannet
# table` (text and JSON), `gannet sweep` (flags and a sweep file), `gannet optimize` (the
# example of docs/optimize.md with its report), `gannet simulate` (JSON, CSV) and the model descriptions
# of both FMI versions (`gannet fmu --descriptions`). Exit 0 when all are identical, 1 with the
# list of files that differ otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
rev=${1:-HEAD}
here=$PWD
base_sha=$(git rev-parse --verify "$rev^{commit}")
work="$here/target/same-outputs"
base_tree="$work/tree-$base_sha"
mkdir -p "$work"

# GANNET_BASE_BIN: a binary already built from REV (skips the second build).
base_bin=${GANNET_BASE_BIN:-$work/target-base/release/gannet}
if [[ -z ${GANNET_BASE_BIN:-} ]]; then
  if [[ ! -d $base_tree ]]; then
    git worktree add --detach "$base_tree" "$base_sha" >/dev/null
  fi
  echo "same-outputs: building $rev ($base_sha) in $base_tree" >&2
  (cd "$base_tree" && cargo build --release --locked --bin gannet --quiet \
    --target-dir "$work/target-base")
fi
echo "same-outputs: building this checkout" >&2
cargo build --release --locked --bin gannet --quiet
new_bin=$(cargo metadata --format-version 1 --no-deps --locked |
  python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')/release/gannet

# The commands, run with binary $1 into folder $2 (inputs from this checkout).
run_all() {
  local g=$1 out=$2
  rm -rf "$out"
  mkdir -p "$out"
  "$g" paper --out "$out/paper" >"$out/paper.txt" 2>"$out/paper.err"
  "$g" table >"$out/table.txt"
  "$g" table --json >"$out/table.json"
  "$g" sweep --cone 45,60,80 --spring rigid,firm,soft --speed 2.2,3.1,5.4 \
    --out "$out/sweep" >"$out/sweep.txt"
  "$g" sweep examples/sweep.toml --set nose.h_body=0.1,0.25 --out "$out/sweep-hbody" \
    >"$out/sweep-hbody.txt"
  "$g" optimize --scenario examples/optimize_80deg.toml \
    --vary projectile.stiffness=2000..30000 --vary projectile.damping=0..100 \
    --minimize c_global_max_body --subject-to "max_compression<=0.005" --json \
    --out "$out/optimize-first" >"$out/optimize.json"
  "$g" optimize --scenario examples/optimize_80deg.toml \
    --vary projectile.stiffness=2000..30000 --vary projectile.damping=0..100 \
    --minimize c_global_max_body --subject-to "c_max_body>=0.5" \
    --speeds 2.2,3.1,5.4 --aggregate worst --max-evaluations 200 --out "$out/optimize" --json \
    >"$out/optimize-report.json"
  "$g" simulate --cone 60 --spring firm --height 0.5 --json >"$out/simulate.json"
  "$g" simulate --scenario examples/neck.toml --json >"$out/simulate-neck.json"
  "$g" simulate --cone 45 --spring 5000 --damping 4 --csv "$out/run.csv" >/dev/null
  "$g" law --cone 80 --depth=0,0.003,0.01 --velocity 5.4 --json >"$out/law.json"
  "$g" fmu --descriptions "$out/descriptions" >/dev/null
}

echo "same-outputs: running both" >&2
run_all "$base_bin" "$work/out-base"
run_all "$new_bin" "$work/out-new"
# What may differ, and how it is made the same before comparing:
# - the outputs name their own folder in places (paths printed, the report's links);
# - the printed logs give wall-clock times ("in 0.006 s", "Total 0.93 s"), the path of the
#   FMU library shipped, and a warning when that library is not the portable one (whether a
#   portable build lies beside a binary depends on what was built there, not on the code);
# - an FMU's binaries/ hold the library built from each tree's code, which a move of code changes
#   byte for byte: an FMU is compared by its list of entries and every entry but the binaries.
normalise() {
  case $1 in
    *.fmu) fmu_text "$1" ;;
    *.txt | *.err)
      sed -E "/is not portable \(the FMUs load only/,/to ship the portable library/d;
        s|$work/out-base|OUT|g; s|$work/out-new|OUT|g; s/ in [0-9.]+ (s|ms)\b/ in TIME/g;
        s/^Total [0-9.]+ s\./Total TIME./; s|^warning: [^ ]*libgannet_fmu[^ ]* |warning: LIBRARY |" "$1" ;;
    *) sed "s|$work/out-base|OUT|g; s|$work/out-new|OUT|g" "$1" ;;
  esac
}
fmu_text() {
  python3 - "$1" <<'PY'
import sys, zipfile
with zipfile.ZipFile(sys.argv[1]) as z:
    for i in sorted(z.infolist(), key=lambda i: i.filename):
        print(i.filename)
        if not i.filename.startswith("binaries/"):
            sys.stdout.buffer.write(z.read(i))
PY
}
differ=()
while IFS= read -r f; do
  rel=${f#"$work/out-base/"}
  if [[ ! -f "$work/out-new/$rel" ]]; then
    differ+=("$rel (missing in this checkout)")
  elif ! cmp -s <(normalise "$f") <(normalise "$work/out-new/$rel"); then
    differ+=("$rel")
  fi
done < <(find "$work/out-base" -type f | sort)
while IFS= read -r f; do
  rel=${f#"$work/out-new/"}
  [[ -f "$work/out-base/$rel" ]] || differ+=("$rel (new in this checkout)")
done < <(find "$work/out-new" -type f | sort)
count=$(find "$work/out-base" -type f | wc -l)
if ((${#differ[@]})); then
  echo "same-outputs: ${#differ[@]} of $count files differ from $rev:" >&2
  printf '  %s\n' "${differ[@]}" >&2
  exit 1
fi
echo "same-outputs: all $count files byte-identical to $rev ($base_sha)"
