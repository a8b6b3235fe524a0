#!/usr/bin/env bash
# SLAM benchmark: runs `semnav slam` in both modes on the shared benchmark logs (intel, aces,
# mit-csail) and scores each trajectory with `semnav eval-slam` (Kuemmerle et al. 2009 relations).
# CPU time and peak RSS are the figures `semnav slam` reports from getrusage (the whole process: log
# loading, SLAM, map and trajectory writing). Prints one table.
#   usage: benchmarks/slam_benchmark.sh [BUILD_DIR (default build/release)] [LOGS...]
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
