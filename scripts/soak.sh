#!/usr/bin/env bash
# The soak of docs/verification.md "Soak" (issue 28): examples/sweeps/soak.yaml (10,000 random
# cases, every policy, channel losses and faults drawn, 10 s each) run twice — once without
# interruption on threads (the release build), once on 2 MPI ranks (the mpi build) interrupted
# by SIGINT twice and resumed — and the two folders' results.jsonl, summary.json and failing
# cases compared byte for byte. The ranks' resident memory is sampled every 2 s.
#   bash scripts/soak.sh [OUT, default out/soak] [CASES, default the spec's 10000]
# Not part of CI (about 40 min on 2 cores): a documented command.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
single="$root/build/release/cli/platoon"
mpi="$root/build/mpi/cli/platoon"
for b in "$single" "$mpi"; do
  [[ -x "$b" ]] || { echo "soak: $b is missing (build the release and mpi presets)" >&2; exit 2; }
done
out="${1:-out/soak}"
cases="${2:-}"
mkdir -p "$out"
spec="$root/examples/sweeps/soak.yaml"
if [[ -n "$cases" ]]; then
  case "$cases" in '' | *[!0-9]*) echo "soak: CASES must be a whole number, got '$cases'" >&2; exit 2 ;; esac
  sed "s/^cases: .*/cases: $cases/" "$spec" > "$out/soak.yaml"
  cp "$root/examples/sweeps/soak-base.yaml" "$out/"
  spec="$out/soak.yaml"
fi
run_mpi=(mpirun --oversubscribe -n 2)
[[ "$(id -u)" == 0 ]] && run_mpi+=(--allow-run-as-root)
log="$out/soak.log"
: > "$log"
ok() { [[ $1 == 0 || $1 == 3 ]]; }  # 3: some case failed a claim, which is data here

# Resident memory [kB] of every platoon process, every 2 s, until the file `stop` appears.
sample() {
  while [[ ! -e "$out/stop" ]]; do
    echo "$(date +%s) $(ps -C platoon -o rss= | awk '{s += $1} END {print s + 0}')"
    sleep 2
  done
}

start=$(date +%s)
rm -rf "$out/threads" "$out/ranks" "$out/stop"
"$single" sweep "$spec" -q -j 2 --out "$out/threads" >> "$log" 2>&1 || ok $? || exit 1
ref=$(($(date +%s) - start))
echo "soak: uninterrupted on 2 threads: $ref s" | tee -a "$log"

sample > "$out/rss.txt" &
sampler=$!
trap 'touch "$out/stop"; wait "$sampler" 2>/dev/null || true' EXIT
# Interrupted at about a third and two thirds of the reference's time, then resumed.
for at in $((ref / 3)) $((ref / 3)) 0; do
  resume=()
  [[ -e "$out/ranks/results.jsonl" ]] && resume=(--resume)
  "${run_mpi[@]}" "$mpi" sweep "$spec" -q --out "$out/ranks" "${resume[@]}" >> "$log" 2>&1 &
  pid=$!
  if (( at > 0 )); then
    sleep "$at"
    kill -INT "$pid"
    status=0; wait "$pid" || status=$?
    echo "soak: interrupted after $at s (exit $status), $(wc -l < "$out/ranks/results.jsonl") lines" | tee -a "$log"
  else
    status=0; wait "$pid" || status=$?
    ok "$status" || { echo "soak: the last resume failed (exit $status)" >&2; exit 1; }
  fi
done
touch "$out/stop"
wait "$sampler" || true
for f in results.jsonl summary.json; do cmp "$out/threads/$f" "$out/ranks/$f"; done
diff -r -x timing.jsonl -x .lock -x identity.json "$out/threads" "$out/ranks" > /dev/null
awk 'NR == 1 {first = $2} {if ($2 > peak) peak = $2; last = $2} END {
  printf "soak: resident memory of the ranks: peak %d MB; first sample %d MB, last %d MB\n",
         peak / 1024, first / 1024, last / 1024 }' "$out/rss.txt" | tee -a "$log"
echo "soak: $(wc -l < "$out/ranks/results.jsonl") cases; interrupted twice and resumed: results.jsonl, summary.json and the failing cases equal the uninterrupted run's" | tee -a "$log"
