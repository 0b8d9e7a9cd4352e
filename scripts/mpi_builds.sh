# Sourced by scripts/mpi_smoke.sh and scripts/soak.sh (after setting `root`): the release build's
# platoon and platoon-mpi (built there where OpenMPI is found), refused with exit 2 when missing,
# and how to start 2 ranks here.
single="$root/build/release/cli/platoon"
mpi="$root/build/release/cli/platoon-mpi"
for b in "$single" "$mpi"; do
  [[ -x "$b" ]] || { echo "$(basename "$0" .sh): $b is missing (bash scripts/test.sh builds it where OpenMPI is, from scripts/install-deps.sh)" >&2; exit 2; }
done
run_mpi=(mpirun --oversubscribe -n 2)
if [[ "$(id -u)" == 0 ]]; then run_mpi+=(--allow-run-as-root); fi
