#!/usr/bin/env bash
# The dissertation's Table 6.2 for our built-in scenes: for 1 and 3 PCA terms, the size and
# compression ratio of the light-field maps alone, with VQ, with BC1 and with VQ+BC1, the matrix
# PSNR after each step and the rendered PSNR against held-out views. Prints Markdown and writes it
# to out/table62/table62.md (the per-run JSON reports sit beside it).
#
#   bash scripts/table62.sh [scene ...]      (default: chess sphere torus)
#
# Captures: lfmsynth defaults (64 training views and 8 test views at 128², 16 spp). Conversion:
# lfmconvert defaults plus --terms K --compare-compression --test-cameras.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build_tools.sh lfmsynth lfmconvert
scenes=("$@")
((${#scenes[@]})) || scenes=(chess sphere torus)
out=out/table62
mkdir -p "$out"
for scene in "${scenes[@]}"; do
  [[ -f $out/$scene/transforms_test.json ]] || ./build/offline/lfmsynth --scene "$scene" --out "$out/$scene" --quiet
  for terms in 1 3; do
    echo "table62: $scene, $terms term(s)" >&2
    ./build/offline/lfmconvert --mesh "$out/$scene/mesh.glb" --cameras "$out/$scene/transforms_train.json" \
      --test-cameras "$out/$scene/transforms_test.json" --terms "$terms" --compare-compression --quiet \
      --out "$out/$scene-$terms.lfm" --report "$out/$scene-$terms.json" >/dev/null
  done
done
python3 scripts/table62.py "$out" "${scenes[@]}" | tee "$out/table62.md"
