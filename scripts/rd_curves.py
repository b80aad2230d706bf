#!/usr/bin/env python3
"""Formats scripts/rd_curves.sh's reports: per scene, bytes and held-out PSNR of each run."""
import json
import os
import sys

LABELS = ["unc", "off", "auto", "q30", "q35", "q40"]
TITLES = {"unc": "uncompressed", "off": "thresholds", "auto": "**auto** (default)"}


def run(folder, scene, label):
    path = os.path.join(folder, f"{scene}-{label}.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        report = json.load(f)
    config = report["compression"]["configurations"][0]
    size = os.path.getsize(os.path.join(folder, f"{scene}-{label}.lfm"))
    rd = report.get("rate_distortion") or {}
    return {"bytes": size, "held_out": config["test_views"]["psnr_db"], "measure": config.get("srgb_psnr_db"),
            "met": rd.get("quality_met"), "seconds": report["total_seconds"]}


def cell(r, reference):
    if r is None:
        return ""
    text = f"{r['held_out']:.2f} dB / {r['bytes'] / 1e6:.3g} MB"
    if reference and r is not reference:
        text += f" ({r['held_out'] - reference['held_out']:+.2f} dB, 1/{reference['bytes'] / r['bytes']:.0f})"
    return text


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    print("Held-out PSNR / file bytes (in brackets: against the uncompressed file)\n")
    print("| scene | " + " | ".join(TITLES.get(l, "--quality " + l[1:]) for l in LABELS) + " |")
    print("|---|" + "---|" * len(LABELS))
    for scene in scenes:
        runs = {l: run(folder, scene, l) for l in LABELS}
        print(f"| {scene} | " + " | ".join(cell(runs[l], runs["unc"]) for l in LABELS) + " |")
    print("\n--quality met (report's PSNR >= Q - 0.1) and default conversion seconds:\n")
    print("| scene | " + " | ".join(f"Q {l[1:]}" for l in LABELS if l.startswith("q")) + " | auto seconds |")
    print("|---|" + "---|" * (sum(l.startswith("q") for l in LABELS) + 1))
    for scene in scenes:
        runs = {l: run(folder, scene, l) for l in LABELS}
        marks = ["" if runs[l] is None else ("yes" if runs[l]["met"] else "**no**") for l in LABELS if l.startswith("q")]
        auto = runs["auto"]
        print(f"| {scene} | " + " | ".join(marks) + f" | {auto['seconds']:.0f} |" if auto else " | |")


if __name__ == "__main__":
    main()
