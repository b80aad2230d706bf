"""Formats lfmconvert reports as the dissertation's Fig. 4.4 (matrix PSNR per term, PCA vs NMF)
and a table of conversion time per stage (Markdown).

usage: python3 scripts/fig44.py DIR scene [scene ...]   (reads DIR/<scene>-<pca|nmf>.json)
"""
import json
import os
import sys


def load(folder, scene, method):
    path = os.path.join(folder, f"{scene}-{method}.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    runs = [(s, m, load(folder, s, m)) for s in scenes for m in ("pca", "nmf")]
    runs = [r for r in runs if r[2] is not None]
    terms = max(len(r["errors"]["every_vertex_k_terms"]) for _, _, r in runs)
    print("Matrix PSNR (dB, peak 1, linear radiance) with every vertex at k terms:\n")
    print("| scene | triangles | method | " + " | ".join(f"k = {k}" for k in range(terms)) + " | chosen per vertex |")
    print("|---|---|---|" + "---|" * terms + "---|")
    for scene, method, r in runs:
        cells = [f"{e['psnr_db']:.2f}" for e in r["errors"]["every_vertex_k_terms"]]
        chosen = r["errors"]["selected_term_counts"]["psnr_db"]
        print(f"| {scene} | {r['mesh']['triangles']} | {method.upper()} | " + " | ".join(cells) +
              f" | {chosen:.2f} |")
    stages = [s["name"] for s in runs[0][2]["stages"]]
    print("\nConversion time per stage (s, wall clock, this machine):\n")
    print("| scene | method | " + " | ".join(stages) + " | total |")
    print("|---|---|" + "---|" * len(stages) + "---|")
    for scene, method, r in runs:
        cells = [f"{s['seconds']:.2f}" for s in r["stages"]]
        print(f"| {scene} | {method.upper()} | " + " | ".join(cells) + f" | {r['total_seconds']:.1f} |")


if __name__ == "__main__":
    main()
