#!/usr/bin/env bash
# Reruns the fuzzing campaign: seeds each target's corpus from meshes the
# project generates (first run only), then runs every target for SECONDS
# (default 60) or RUNS executions, whichever comes first, resuming from the
# corpora in fuzz/corpus/ so they grow across runs. Appends one line per
# target (date, target, seconds taken, executions, coverage in edges, corpus
# files, crash files, libFuzzer's exit status) to fuzz/campaign.tsv.
#
#   fuzz/campaign.sh [SECONDS] [RUNS]
#
# Needs cargo-fuzz (cargo install cargo-fuzz) and libFuzzer's nightly flags,
# which RUSTC_BOOTSTRAP=1 enables on the stable toolchain.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
runs="${2:-1000000}"
export RUSTC_BOOTSTRAP=1
# FUZZ_TARGETS="read_obj soup" runs only those (two shells can share the two cores).
read -r -a targets <<< "${FUZZ_TARGETS:-read_obj read_ply read_off read_stl soup decode_emq}"

# Seeds: an octahedron in every format, and its .emq, written by empiq.
if [ ! -d fuzz/corpus/read_obj ]; then
  cargo build --release -q -p empiq-cli
  empiq=target/release/empiq
  seeds=$(mktemp -d)
  printf 'v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\nf 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n' > "$seeds/oct.obj"
  "$empiq" decompose "$seeds/oct.obj" -o "$seeds/oct.emq" -q
  "$empiq" reconstruct "$seeds/oct.emq" -o "$seeds/oct.ply" -q
  "$empiq" reconstruct "$seeds/oct.emq" -o "$seeds/oct.off" -q
  "$empiq" export "$seeds/oct.emq" -o "$seeds/oct-ascii.ply" --ascii -q
  {
    echo "solid oct"
    echo "facet normal 0 0 1"; echo "outer loop"
    echo "vertex 1 0 0"; echo "vertex 0 1 0"; echo "vertex 0 0 1"
    echo "endloop"; echo "endfacet"; echo "endsolid oct"
  } > "$seeds/oct.stl"
  for t in "${targets[@]}"; do mkdir -p "fuzz/corpus/$t"; done
  cp "$seeds/oct.obj" fuzz/corpus/read_obj/
  cp "$seeds/oct.ply" "$seeds/oct-ascii.ply" fuzz/corpus/read_ply/
  printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n1 1 1\n5 0 1 2 -1 3\n' > fuzz/corpus/read_ply/seed-tristrips.ply
  cp "$seeds/oct.off" fuzz/corpus/read_off/
  cp "$seeds/oct.stl" fuzz/corpus/read_stl/
  cp "$seeds/oct.emq" fuzz/corpus/decode_emq/
  head -c 200 /dev/zero > fuzz/corpus/soup/zeros
  rm -rf "$seeds"
fi

mkdir -p fuzz/logs
for t in "${targets[@]}"; do
  log="fuzz/logs/$t.log"
  start=$(date +%s)
  set +e
  (cd fuzz && cargo fuzz run -O "$t" "corpus/$t" -- \
      -max_total_time="$seconds" -runs="$runs" -max_len=65536 \
      -rss_limit_mb=2048 -print_final_stats=1) > "$log" 2>&1
  status=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  files=$(find "fuzz/corpus/$t" -type f | wc -l)
  crashes=$(find fuzz/artifacts/"$t" -type f 2>/dev/null | wc -l)
  printf '%s\t%s\t%s s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%F)" "$t" "$elapsed" "$execs" "$cov" "$files" "$crashes" "$status" \
    | tee -a fuzz/campaign.tsv
done
