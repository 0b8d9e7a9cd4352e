# Sourced by scripts/mpi_smoke.sh and scripts/soak.sh (after setting `root`): the release and
# mpi builds' binaries, refused with exit 2 when missing, and how to start 2 ranks here.
single="$root/build/release/cli/platoon"
mpi="$root/build/mpi/cli/platoon"
for b in "$single" "$mpi"; do
  [[ -x "$b" ]] || { echo "$(basename "$0" .sh): $b is missing (build the release and mpi presets)" >&2; exit 2; }
done
run_mpi=(mpirun --oversubscribe -n 2)
if [[ "$(id -u)" == 0 ]]; then run_mpi+=(--allow-run-as-root); fi
