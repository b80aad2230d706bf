#!/usr/bin/env bash
# The dissertation's Fig. 5.3 for our built-in chess scene, plus the speed-against-error table:
# lfmview --benchmark (1024x768, every term count, multi-pass and fused, BC1 native and decoded)
# on the default conversion (VQ + BC1) and on the uncompressed PCA and NMF conversions of
# scripts/fig44.sh (4 terms, RGBA16F), each against the capture's 8 held-out views. Writes
# out/fig53/<name>.{txt,json,csv,png} and prints the tables.
#
#   bash scripts/fig53.sh        (runs scripts/fig44.sh chess first if its files are missing)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build_tools.sh lfmsynth lfmconvert lfmview
[[ -f out/fig44/chess-nmf.lfm && -f out/fig44/chess-pca.lfm ]] || bash scripts/fig44.sh chess >/dev/null
capture=out/table62/chess
out=out/fig53
mkdir -p "$out"
[[ -f $out/chess-default.lfm ]] ||
  ./build/offline/lfmconvert --mesh $capture/mesh.glb --cameras $capture/transforms_train.json \
    --out "$out/chess-default.lfm" --quiet >/dev/null
for name in chess-default ../fig44/chess-pca ../fig44/chess-nmf; do
  base=$(basename "$name")
  echo "fig53: $base" >&2
  ./build/app/lfmview --benchmark "$out/$name.lfm" --reference $capture/transforms_test.json --frames 12 --quiet \
    --json "$out/$base.json" --csv "$out/$base.csv" --plot "$out/$base.png" | tee "$out/$base.txt"
done
