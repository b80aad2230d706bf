#!/usr/bin/env bash
# The dissertation's Fig. 4.4 for our built-in scenes: matrix PSNR over the vertex light-field
# matrices against the number of terms, PCA against NMF, plus the conversion time per stage.
# Prints Markdown and writes it to out/fig44/fig44.md (the JSON reports sit beside it).
#
#   bash scripts/fig44.sh [scene ...]      (default: chess sphere torus)
#
# Captures: lfmsynth defaults (64 training views and 8 test views at 128², 16 spp), shared with
# scripts/table62.sh. Conversion: lfmconvert defaults plus --terms 4 --method pca|nmf
# --compression none (the factorisation's own error, before any compression).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build_tools.sh lfmsynth lfmconvert
scenes=("$@")
((${#scenes[@]})) || scenes=(chess sphere torus)
captures=out/table62
out=out/fig44
mkdir -p "$out" "$captures"
for scene in "${scenes[@]}"; do
  [[ -f $captures/$scene/transforms_test.json ]] ||
    ./build/offline/lfmsynth --scene "$scene" --out "$captures/$scene" --quiet
  for method in pca nmf; do
    echo "fig44: $scene, $method" >&2
    ./build/offline/lfmconvert --mesh "$captures/$scene/mesh.glb" --cameras "$captures/$scene/transforms_train.json" \
      --terms 4 --method "$method" --compression none --quiet \
      --out "$out/$scene-$method.lfm" --report "$out/$scene-$method.json" >/dev/null
  done
done
python3 scripts/fig44.py "$out" "${scenes[@]}" | tee "$out/fig44.md"
