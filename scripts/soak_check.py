#!/usr/bin/env python3
"""Checks a finished `mpcb run` directory the way a soak is judged, and prints its figures.

    scripts/soak_check.py DIR [--max-growth-mib M]

Fails (exit 1), saying why, when a drive of the run has no record, the summary is missing or
counts other drives, any record, replay or the summary holds a non-finite number (NaN or
Infinity, or null where the writer put one), or the resident memory grows across the run: the
median resident size over the last fifth of the drives (in the order they ended) exceeds the
median over the second fifth (the first drives warm the allocator) by more than M MiB (default 16).
Prints the outcomes by reason, the resident and peak memory and the slope of resident memory
per 100 drives, as JSON.
"""
import argparse
import json
import math
import os
import statistics
import sys


def non_finite(value, path="$"):
    """Paths inside a JSON value that hold null, NaN or ±Infinity."""
    if value is None:
        return [path]
    if isinstance(value, float) and not math.isfinite(value):
        return [path]
    if isinstance(value, dict):
        return [p for k, v in value.items() for p in non_finite(v, f"{path}.{k}")]
    if isinstance(value, list):
        return [p for i, v in enumerate(value) for p in non_finite(v, f"{path}[{i}]")]
    return []


def load(path, problems):
    try:
        with open(path, encoding="utf-8") as f:
            # Python's reader accepts NaN/Infinity literals; they are reported like null.
            return json.load(f)
    except (OSError, ValueError) as e:
        problems.append(f"{path}: cannot be read as JSON ({e})")
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dir")
    parser.add_argument("--max-growth-mib", type=float, default=16.0)
    args = parser.parse_args()
    problems = []
    run = load(os.path.join(args.dir, "run.json"), problems)
    summary = load(os.path.join(args.dir, "summary.json"), problems)
    if run is None or summary is None:
        print("\n".join(problems), file=sys.stderr)
        return 1

    first, last = (int(x) for x in run["shard"].split("/"))
    drives = run["drives_per_scenario"]
    lo, hi = drives * first // last, drives * (first + 1) // last
    records = []
    for sc in run["scenarios"]:
        for seed in range(run["base_seed"] + lo, run["base_seed"] + hi):
            path = os.path.join(args.dir, "records", f"{sc['name']}_{seed}.json")
            if not os.path.exists(path):
                problems.append(f"{path}: missing (the drive was not recorded)")
                continue
            rec = load(path, problems)
            if rec is None:
                continue
            problems += [f"{path}: {p} is not a finite number" for p in non_finite(rec)]
            if rec.get("replay"):
                replay = os.path.join(args.dir, rec["replay"])
                data = load(replay, problems)
                if data is not None:
                    problems += [f"{replay}: {p} is not a finite number" for p in non_finite(data)]
            records.append((os.stat(path).st_mtime_ns, sc["name"], seed, rec))
    problems += [f"summary.json: {p} is not a finite number" for p in non_finite(summary)]
    counted = sum(s["drives"] for s in summary["scenarios"].values())
    if counted != len(run["scenarios"]) * (hi - lo):
        problems.append(f"summary.json counts {counted} drives, the run has {len(run['scenarios']) * (hi - lo)}")

    records.sort(key=lambda r: r[0])  # the order the drives ended in
    rss = [r[3].get("memory", {}).get("rss_mib", 0.0) for r in records]
    heap = [r[3].get("memory", {}).get("heap_mib", 0.0) for r in records]
    peak = [r[3].get("memory", {}).get("peak_rss_mib", 0.0) for r in records]
    report = {"drives": len(records), "outcomes": {}}
    for _, name, _, rec in records:
        key = rec["reason"] or "success"
        report["outcomes"].setdefault(name, {}).setdefault(key, 0)
        report["outcomes"][name][key] += 1
    report["successes"] = {n: s["successes"] for n, s in summary["scenarios"].items()}
    if len(rss) >= 10:  # fewer: no growth to judge
        fifth = len(rss) // 5
        early, late = statistics.median(rss[fifth:2 * fifth]), statistics.median(rss[-fifth:])
        n = len(rss)
        mean_x, mean_y = (n - 1) / 2, statistics.fmean(rss)
        slope = sum((i - mean_x) * (y - mean_y) for i, y in enumerate(rss)) / sum((i - mean_x) ** 2 for i in range(n))
        report["rss_mib"] = {"first": rss[0], "min": min(rss), "max": max(rss), "last": rss[-1],
                             "median_second_fifth": early, "median_last_fifth": late,
                             "slope_per_100_drives": 100 * slope}
        report["peak_rss_mib"] = {"after_first_drive": peak[0], "at_end": peak[-1]}
        report["heap_mib"] = {"first": heap[0], "max": max(heap), "last": heap[-1],
                              "median_second_fifth": statistics.median(heap[fifth:2 * fifth]),
                              "median_last_fifth": statistics.median(heap[-fifth:])}
        if late - early > args.max_growth_mib:
            problems.append(f"resident memory grew from {early:.1f} MiB (median, second fifth of the drives) "
                            f"to {late:.1f} MiB (last fifth): more than {args.max_growth_mib} MiB")
    if any("memory" not in r[3] for r in records):
        problems.append("some records carry no memory figures (made by an earlier mpcb)")
    print(json.dumps(report, indent=2))
    if problems:
        print(f"soak check of {args.dir}: {len(problems)} problem(s)", file=sys.stderr)
        for p in problems[:50]:
            print("  " + p, file=sys.stderr)
        return 1
    print(f"soak check of {args.dir}: passed", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
