#!/usr/bin/env bash
# The MPI sweep (docs/sweeps.md) against the single-process one: `mpirun -n 2` of platoon-mpi
# must write the same results.jsonl and summary.json as platoon with one thread, and a sweep
# started in one process must resume on 2 ranks to the same files.
#   bash scripts/mpi_smoke.sh        (after cmake --build --preset release, which builds platoon-mpi)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=scripts/mpi_builds.sh
source "$root/scripts/mpi_builds.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/spec.yaml" <<'YAML'
name: mpi-smoke
cases: 24
seed: 9
vehicles: {count: [2, 6]}
vary:
  duration: {values: [2]}
  metrics.t_settle: {values: [1]}
  trigger.policy: {values: [self, event, self+guard, periodic]}
  trigger.s_D: [0.03, 0.1]
YAML
# Exit 3 (some case failed a claim) is data here; mpirun's note about it goes to the log.
status() { "$@" 2>> "$tmp/log" || [[ $? == 3 ]] || { cat "$tmp/log" >&2; return 1; }; }
status "$single" sweep "$tmp/spec.yaml" -q -j 1 --out "$tmp/one" > /dev/null
status "${run_mpi[@]}" "$mpi" sweep "$tmp/spec.yaml" -q -j 1 --out "$tmp/two" > /dev/null
cmp "$tmp/one/results.jsonl" "$tmp/two/results.jsonl"
cmp "$tmp/one/summary.json" "$tmp/two/summary.json"
# Resume across rank counts: the first 9 lines (and half a tenth) as one process left them.
mkdir "$tmp/three"
cp "$tmp/spec.yaml" "$tmp/three/sweep.yaml"
cp "$tmp/one/identity.json" "$tmp/three/identity.json"  # what the sweep was started with
{ head -n 9 "$tmp/one/results.jsonl"; sed -n 10p "$tmp/one/results.jsonl" | head -c 40; } > "$tmp/three/results.jsonl"
status "${run_mpi[@]}" "$mpi" sweep "$tmp/spec.yaml" -q -j 1 --out "$tmp/three" --resume > /dev/null
cmp "$tmp/one/results.jsonl" "$tmp/three/results.jsonl"
workers=$(grep -c '"worker":1000' "$tmp/two/timing.jsonl" || true)
resumed=$(grep -c '"worker":1000' "$tmp/three/timing.jsonl" || true)
# Two one-rank sweeps into one folder could also match; a case run on rank 1 proves MPI ran (in
# either run: rank 0 alone might finish a run's short cases before rank 1 asks).
[[ $((workers + resumed)) -gt 0 ]] || { echo "mpi_smoke: rank 1 ran no case: $mpi is not sharing over MPI" >&2; exit 1; }
echo "mpi_smoke: 2 ranks and 1 process wrote identical results ($workers of 24 cases on rank 1); resume across rank counts identical"
