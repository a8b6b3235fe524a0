#!/usr/bin/env bash
# SLAM benchmark: runs `semnav slam` in both modes on the shared benchmark logs (intel, aces,
# mit-csail) and scores each trajectory with `semnav eval-slam` (Kuemmerle et al. 2009 relations).
# CPU time and peak RSS are the figures `semnav slam` reports from getrusage (the whole process: log
# loading, SLAM, map and trajectory writing). Prints one table.
#   usage: benchmarks/slam_benchmark.sh [BUILD_DIR (default build/release)] [LOGS...]
#
# Measured 2026-12-14 11:46 UTC, `benchmarks/slam_benchmark.sh build/release` (commit 7f48943), shared
# 2-core VM, load 1.4-2 (nothing else running; CPU seconds still vary by about +-30 % between runs:
# rbpf mit-csail 11.1 s here, 12.0 s twice right after; under load 4-5 graph intel 9.5-11.9 s):
#   | log       | mode  | abs. transl. error (m) | abs. rot. (deg) | CPU (s) | peak RSS (MB) |
#   | intel     | graph | 0.0174 +- 0.0122       | 0.295           | 9.09    | 128.6         |
#   | intel     | rbpf  | 0.0302 +- 0.0295       | 0.877           | 7.72    | 81.3          |
#   | aces      | graph | 0.0343 +- 0.0317       | 0.347           | 4.05    | 131.7         |
#   | aces      | rbpf  | 0.1952 +- 0.8341       | 0.936           | 4.89    | 89.8          |
#   | mit-csail | graph | 0.0278 +- 0.0234       | 0.328           | 3.68    | 110.4         |
#   | mit-csail | rbpf  | 0.0399 +- 0.0326       | 1.478           | 11.09   | 96.0          |
# The aces relations are not consistent among themselves at that level: `semnav eval-slam` prints
# how far triangles of relations miss closing (aces ~0.033 m per relation, intel 0.012, mit-csail
# 0.027). rbpf CPU: the dense tile table and no-op writes that keep tiles shared (rbpf.h,
# internal/tiled_map.h) took 14-19 % off, identical trajectories (side by side: aces 6.6-6.8 -> 5.4 s).
# rbpf rows: measured 09:06 UTC (load 2-4) after the in-between scans were blended (rbpf.h,
# internal/update_blend.h; before: intel 0.0420, aces 0.2012, mit-csail 0.0484 m). Aces rbpf at the
# default seed 42 breaks the loop; seeds 1-5: 0.042, 0.041, 0.054, 0.044, 0.042 m (GMapping 0.059).
# Graph mode: odometry edges between consecutive nodes and loop windows sized by the path through the
# graph (graph_slam.h odometry_edges, loop_window_from_graph_distance; before: intel 0.0176, aces
# 0.0349, mit-csail 0.0276 m; means over five jittered runs in graph_slam.h). aces misses 0.031 m: its
# short relations cap it near 0.031 even with every long relation exact (docs/ARCHITECTURE.md, "aces
# and the 0.031 m target"; point-to-line ICP of each relation's two scans does not reproduce them
# either: benchmarks/slam_relations_icp.cc). Before: the 05:50 table (intel 0.0176 / 9.32 s / 126.9 MB, aces 0.0349 /
# 5.44 s / 134.7 MB, mit-csail 0.0276 / 5.01 s / 107.9 MB).
# Earlier: sub-cell kernels (graph_slam.h sub_cell_field; before: intel 0.0182, aces 0.0360,
# mit-csail 0.0280 m) and FieldPyramid built with SIMD cv::max (aces' 528 pyramid builds were half
# its CPU: 6.5-7.0 -> 4.4-4.5 s back to back, identical trajectory). Before the occupancy-weighted
# front-end field (graph_slam.h front_end_field_by_occupancy): graph intel 0.0197 m / 9.25 s, aces
# 0.0378 m / 5.43 s, mit-csail 0.0296 m / 4.06 s.
# Targets (issue 3): <= 0.031 m on all three (aces misses), CPU <= 1/5 of GMapping's (intel <= ~11 s,
# aces <= 5.8 s, mit-csail <= 10.8 s), intel peak RSS <= 136 MB.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
shift || true
logs=("$@")
[ ${#logs[@]} -eq 0 ] && logs=(intel aces mit-csail)
semnav="$build/semnav"
shared="${SEMNAV_SHARED_DIR:-../shared}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
printf "| log | mode | abs. transl. error (m) | abs. rot. error (deg) | relations | CPU (s) | peak RSS (MB) | integrated scans |\n"
printf "|---|---|---|---|---|---|---|---|\n"
for name in "${logs[@]}"; do
  dir="$shared/datasets/laser/$name"
  log="$(ls "$dir"/*.clf.gz)"
  for mode in graph rbpf; do
    summary="$("$semnav" slam "$log" --mode "$mode" --out "$out/$name-$mode.yaml" --trajectory "$out/$name-$mode.txt" 2>/dev/null)"
    "$semnav" eval-slam "$out/$name-$mode.txt" "$dir/$name.relations" --log "$log" --json >"$out/eval.json"
    cpu="$(grep '^cpu time' <<<"$summary" | awk '{print $3}')"
    rss="$(grep '^peak memory' <<<"$summary" | awk '{print $3}')"
    integrated="$(grep '^integrated scans' <<<"$summary" | awk '{print $3}')"
    python3 - "$out/eval.json" "$name" "$mode" "$cpu" "$rss" "$integrated" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
name, mode, cpu, rss, integrated = sys.argv[2:]
t, a = r["translation_abs_m"], r["rotation_abs_deg"]
print(f"| {name} | {mode} | {t['mean']:.4f} ± {t['std']:.4f} | {a['mean']:.3f} ± {a['std']:.3f} | {r['relations']} | {cpu} | {rss} | {integrated} |")
PY
  done
done
