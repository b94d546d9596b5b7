#!/usr/bin/env python3
"""Pool `./run eval` missions per scene and group of three seeds (docs/simulation.md's tables).

Reads DIR/<scene>-<seed>/report/metrics.json (as `sightline evaluate` writes them) and prints
one markdown row per scene and seed group 1-3, 4-6, ...: proposals, precision (true / all),
artifact recall (found / all), the median range ratio over the group's artifacts (and each
mission's median), rocks proposed / visible frames, false positives per 100 frames in depth and
full mode (summed clusters / summed frames; "-" when that mode was not replayed) and true
proposals per matched object; then one row per scene over all its missions. A second table
pools the PTZ artifact reports as DARPA scored them (metrics.json "detections"), per scene and
over every mission: artifacts found / all, correct / all reports, correct reports per found
artifact.

Usage: python3 scripts/eval_pool.py DIR
"""
import argparse
import collections
import json
import pathlib
import statistics


def fp_per_100(missions, mode):
    runs = [a for m in missions for a in m.get("ablation", []) if a["mode"] == mode]
    frames = sum(a["frames"] for a in runs)
    if not frames:
        return "-"
    return f"{100.0 * sum(a['false_positive_clusters'] for a in runs) / frames:.{0 if mode == 'depth' else 1}f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dir", type=pathlib.Path)
    args = parser.parse_args()
    groups = collections.defaultdict(list)
    for path in sorted(args.dir.glob("*/report/metrics.json")):
        scene, seed = path.parts[-3].rsplit("-", 1)
        first = (int(seed) - 1) // 3 * 3 + 1
        groups[(scene, first)].append((int(seed), json.loads(path.read_text())))
    order = {"mine": 0, "urban": 1, "cave": 2}
    print("| scene | seeds | proposals | precision | artifact recall | range ratio | rocks "
          "| FP/100 depth / full | proposals per object |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    every = collections.defaultdict(list)
    for (scene, first), items in sorted(groups.items(), key=lambda g: (order.get(g[0][0], 9), g[0])):
        missions = [m for _, m in sorted(items, key=lambda i: i[0])]
        every[scene].extend(missions)
        print(row(scene, f"{first}-{first + 2}", missions))
    for scene, missions in sorted(every.items(), key=lambda e: order.get(e[0], 9)):
        print(row(scene, "all", missions))
    scored = {scene: [m for m in missions if "detections" in m] for scene, missions in every.items()}
    if any(scored.values()):
        print()
        print("| scene | missions | PTZ DARPA recall | report precision | reports per found artifact |")
        print("| --- | --- | --- | --- | --- |")
        for scene, missions in sorted(scored.items(), key=lambda e: order.get(e[0], 9)):
            print(detection_row(scene, missions))
        print(detection_row("all", [m for missions in scored.values() for m in missions]))


def detection_row(scene, missions):
    darpa = [m["detections"]["ptz"]["darpa"] for m in missions]
    artifacts = sum(d["artifacts"] for d in darpa)
    found = sum(d["found"] for d in darpa)
    reports = sum(d["reports"] for d in darpa)
    correct = sum(d["correct_reports"] for d in darpa)
    share = lambda a, b: f"{a}/{b} = {100.0 * a / b:.1f} %" if b else "-"
    return (f"| {scene} | {len(missions)} | {share(found, artifacts)} | {share(correct, reports)} "
            f"| {correct / found if found else 0.0:.2f} |")


def row(scene, seeds, missions):
    proposals = sum(m["proposals"] for m in missions)
    true = sum(m["true_proposals"] for m in missions)
    artifacts = sum(m["artifacts"] for m in missions)
    found = sum(m["artifacts_found"] for m in missions)
    matched = sum(m["objects_matched"] for m in missions)
    ratios = [a["ratio"] for m in missions for a in m["per_artifact"] if a.get("ratio")]
    each = ", ".join(f"{m['median_range_ratio']:.2f}" for m in missions
                     if m.get("median_range_ratio") is not None) if seeds != "all" else ""
    ratio = f"{statistics.median(ratios):.2f}" if ratios else "-"
    ratio += f" ({each})" if each else f" over {len(ratios)} artifacts"
    visible = sum(m.get("rock_visible_frames", 0) for m in missions)
    rocks = (f"{100.0 * sum(m.get('rock_proposed_frames', 0) for m in missions) / visible:.2f} %"
             if visible else "-")
    return (f"| {scene} | {seeds} | {proposals} "
            f"| {100.0 * true / proposals if proposals else 0.0:.1f} % "
            f"| {found}/{artifacts} = {100.0 * found / artifacts if artifacts else 0.0:.1f} % "
            f"| {ratio} | {rocks} "
            f"| {fp_per_100(missions, 'depth')} / {fp_per_100(missions, 'full')} "
            f"| {true / matched if matched else 0.0:.2f} |")

if __name__ == "__main__":
    main()
