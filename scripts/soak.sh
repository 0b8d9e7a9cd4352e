#!/usr/bin/env bash
# The soak of docs/verification.md "Soak (issue 28)": examples/sweeps/soak.yaml (10,000 random
# cases, every policy, channel losses and faults drawn, 10 s each) run twice — once without
# interruption on threads (the release build), once on 2 MPI ranks (platoon-mpi) interrupted
# by SIGINT twice and resumed — and the two folders' results.jsonl, summary.json and failing
# cases compared byte for byte. The ranks' resident memory is sampled every 2 s.
#   bash scripts/soak.sh [OUT, default out/soak] [CASES, default the spec's 10000]
#   SOAK_REUSE_SECONDS=S bash scripts/soak.sh OUT   (keep OUT's uninterrupted run, which took S s)
# Not part of CI (about 40 min on 2 cores): a documented command.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=scripts/mpi_builds.sh
source "$root/scripts/mpi_builds.sh"
out="${1:-out/soak}"
cases="${2:-}"
mkdir -p "$out"
spec="$root/examples/sweeps/soak.yaml"
if [[ -n "$cases" ]]; then
  case "$cases" in '' | *[!0-9]* | 0*) echo "soak: CASES must be a whole number >= 1, got '$cases'" >&2; exit 2 ;; esac
  sed "s/^cases: .*/cases: $cases/" "$spec" > "$out/soak.yaml"
  cp "$root/examples/sweeps/soak-base.yaml" "$out/"
  spec="$out/soak.yaml"
fi
log="$out/soak.log"
: > "$log"
ok() { [[ $1 == 0 || $1 == 3 ]]; }  # 3: some case failed a claim, which is data here

# Resident memory [kB] of the ranks (the processes of platoon-mpi, nothing else on
# the machine), every 2 s, until the file `stop` appears; `phase N` lines mark each start.
sample() {
  while [[ ! -e "$out/stop" ]]; do
    pids=$(pgrep -d, -f "^$mpi sweep" || true)
    [[ -n "$pids" ]] && echo "$(date +%s) $(ps -o rss= -p "$pids" | awk '{s += $1} END {print s + 0}')"
    sleep 2
  done
}

rm -rf "$out/ranks" "$out/stop"
if [[ -n "${SOAK_REUSE_SECONDS:-}" && -s "$out/threads/summary.json" ]]; then
  # SOAK_REUSE_SECONDS=982: the uninterrupted run of an earlier soak in OUT is kept (it took
  # that long), and only the interrupted one runs again.
  case "$SOAK_REUSE_SECONDS" in *[!0-9]* | 0*) echo "soak: SOAK_REUSE_SECONDS must be a whole number >= 1" >&2; exit 2 ;; esac
  ref=$SOAK_REUSE_SECONDS
  echo "soak: the uninterrupted run in $out/threads is reused ($ref s)" | tee -a "$log"
else
  start=$(date +%s)
  rm -rf "$out/threads"
  "$single" sweep "$spec" -q -j 2 --out "$out/threads" >> "$log" 2>&1 || ok $? || exit 1
  ref=$(($(date +%s) - start))
  echo "soak: uninterrupted on 2 threads: $ref s" | tee -a "$log"
fi

: > "$out/rss.txt"
sample >> "$out/rss.txt" &  # both it and the phase marks append
sampler=$!
trap 'touch "$out/stop"; wait "$sampler" 2>/dev/null || true' EXIT
# Interrupted at about a third and two thirds of the reference's time, then resumed.
total=$(wc -l < "$out/threads/results.jsonl")
at=$((ref / 3))
(( at >= 1 )) || at=1
phase=0
for wait_s in "$at" "$at" 0; do
  resume=()
  [[ -e "$out/ranks/identity.json" ]] && resume=(--resume)
  echo "phase $((++phase))" >> "$out/rss.txt"
  "${run_mpi[@]}" "$mpi" sweep "$spec" -q --out "$out/ranks" "${resume[@]}" >> "$log" 2>&1 &
  pid=$!
  if (( wait_s > 0 )); then
    sleep "$wait_s"
    kill -INT "$pid" 2> /dev/null || true
    status=0; wait "$pid" || status=$?
    lines=$(wc -l < "$out/ranks/results.jsonl" 2> /dev/null || echo 0)
    echo "soak: interrupted after $wait_s s (exit $status), $lines lines" | tee -a "$log"
    # Interrupted for real: not finished (0, or 3 for failed claims) and not every case written.
    if ok "$status" || (( lines >= total )); then
      echo "soak: the run finished before its interrupt; use more cases" >&2; exit 1
    fi
  else
    status=0; wait "$pid" || status=$?
    ok "$status" || { echo "soak: the last resume failed (exit $status)" >&2; exit 1; }
  fi
done
touch "$out/stop"
wait "$sampler" || true
for f in results.jsonl summary.json; do cmp "$out/threads/$f" "$out/ranks/$f"; done
diff -r -q -x timing.jsonl -x .lock -x identity.json "$out/threads" "$out/ranks" ||
  { echo "soak: the interrupted run's folder differs from the uninterrupted one's" >&2; exit 1; }
# Flat memory: per phase (a process's life), the first samples, the peak and the last.
awk '$1 == "phase" {p = $2; next} {n[p]++; if (n[p] <= 5) first[p] += $2; if ($2 > peak[p]) peak[p] = $2; last[p] = $2}
  END {for (k = 1; k <= p; ++k) printf "soak: phase %d, resident memory of the 2 ranks: first 10 s %.0f MB, peak %.0f MB, last %.0f MB (%d samples)\n",
       k, first[k] / (n[k] < 5 ? n[k] : 5) / 1024, peak[k] / 1024, last[k] / 1024, n[k]}' "$out/rss.txt" | tee -a "$log"
echo "soak: $(wc -l < "$out/ranks/results.jsonl") cases; interrupted twice and resumed: results.jsonl, summary.json and the failing cases equal the uninterrupted run's" | tee -a "$log"
