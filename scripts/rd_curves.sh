#!/usr/bin/env bash
# Rate–distortion curves of the built-in scenes: file bytes against held-out PSNR (clean
# references, lfmsynth's 1024-spp test views) for the uncompressed reference, the fixed
# thresholds, --quality auto (the default) and fixed --quality targets. Prints Markdown and writes
# it to out/rd/rd.md (the per-run JSON reports sit beside it).
#
#   bash scripts/rd_curves.sh [scene ...]   (default: every built-in scene and the rough albedo variants)
#
# A scene is an lfmsynth --scene name, or rough@A for the rough scene at --albedo-scale A.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build_tools.sh lfmsynth lfmconvert
scenes=("$@")
((${#scenes[@]})) || scenes=(photo chess textured sphere mirror torus rough@1 rough@4 rough@16)
runs=("unc:--compression none --max-error 0 --min-term-gain 0" "auto:--quality auto" "off:--quality off"
      "q30:--quality 30" "q35:--quality 35" "q40:--quality 40")
out=out/rd
mkdir -p "$out"
for scene in "${scenes[@]}"; do
  name=${scene/@/-x}
  synth=(--scene "${scene%@*}")
  [[ $scene == *@* ]] && synth+=(--albedo-scale "${scene#*@}")
  [[ -f $out/$name/transforms_test.json ]] || ./build/offline/lfmsynth "${synth[@]}" --out "$out/$name" --quiet
  for run in "${runs[@]}"; do
    label=${run%%:*}
    [[ -f $out/$name-$label.json ]] && continue
    echo "rd_curves: $name, $label" >&2
    # shellcheck disable=SC2086  # the options are words
    ./build/offline/lfmconvert --mesh "$out/$name/mesh.glb" --cameras "$out/$name/transforms_train.json" \
      --test-cameras "$out/$name/transforms_test.json" --quiet ${run#*:} \
      --out "$out/$name-$label.lfm" --report "$out/$name-$label.json" >/dev/null
  done
done
python3 scripts/rd_curves.py "$out" "${scenes[@]/@/-x}" | tee "$out/rd.md"
