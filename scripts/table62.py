"""Formats lfmconvert --compare-compression reports as the dissertation's Table 6.2 (Markdown).

usage: python3 scripts/table62.py DIR scene [scene ...]   (reads DIR/<scene>-<terms>.json)
"""
import json
import os
import sys


def mib(n):
    return f"{n / 2**20:.2f} MiB" if n >= 2**20 else f"{n / 1024:.1f} KiB"


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    print("| scene | terms | triangles | resampled | config | bytes | ratio (resampled) | ratio (images) "
          "| matrix PSNR dB | test PSNR dB | .lfm (no META) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for scene in scenes:
        for terms in (1, 3):
            path = os.path.join(folder, f"{scene}-{terms}.json")
            if not os.path.exists(path):
                continue
            with open(path) as f:
                report = json.load(f)
            sizes, comp = report["sizes"], report["compression"]
            order = {"maps": 0, "VQ": 1, "BC1": 2, "VQ+BC1": 3}
            for c in sorted(comp["configurations"], key=lambda c: order[c["name"]]):
                psnr = c["matrix_error"]["psnr_db"]
                test = c.get("test_views", {}).get("psnr_db")
                print(f"| {scene} | {terms} | {report['mesh']['triangles']} | {mib(sizes['resampled_bytes'])} "
                      f"| {c['name']} | {mib(c['bytes'])} | {c['ratio_resampled']:.0f}:1 "
                      f"| {c['ratio_images']:.1f}:1 | {psnr:.2f} | "
                      f"{'' if test is None else f'{test:.2f}'} | {mib(c['file_bytes_without_meta'])} |")
    print()
    print("bytes: 24-bit texels of the maps themselves for uncompressed maps and VQ codebooks (the "
          "dissertation's convention), stored BC1 atlases with their scale/bias tables otherwise. Matrix PSNR: "
          "factorisation and compression errors over the vertex light-field matrices. Test PSNR: CPU reference "
          "render of the held-out views, foreground pixels, sRGB.")


if __name__ == "__main__":
    main()
