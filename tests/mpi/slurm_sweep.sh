#!/usr/bin/env bash
# `rheo sweep --emit slurm --ranks P` writes a job array whose tasks start each case's P ranks
# with srun. Without Slurm here, the array tasks are run by hand with an srun that starts the
# ranks through mpirun (SLURM_NTASKS of them); the cases must finish with the results of the
# same sweep run locally by the serial build.
# Usage: slurm_sweep.sh SERIAL_RHEO MPI_RHEO CONFIGS WORKDIR
set -uo pipefail
serial="$1"; mpi="$2"; configs="$3"; work="$4"
source "$(cd "$(dirname "$0")/../cli" && pwd)/common.sh"
export OMP_WAIT_POLICY=PASSIVE
rm -rf "$work"; mkdir -p "$work/bin"; cd "$work"
cat > bin/srun <<'SH'
#!/bin/bash
exec mpirun --oversubscribe --allow-run-as-root --bind-to none -np "$SLURM_NTASKS" "$@"
SH
chmod +x bin/srun
args=("$configs/dam_break.yaml" --set time.steps=60 --sweep kernel.support_radius=2.2,2.6 --metrics kinetic_energy)
"$serial" sweep "${args[@]}" -o local -j 1 --threads 1 > /dev/null || fail "local sweep"
"$serial" sweep "${args[@]}" -o refused --emit slurm --ranks 2 > /dev/null 2> refused.err
[ $? = 2 ] || fail "a serial build accepted --ranks 2"
"$mpi" sweep "${args[@]}" -o slurm --emit slurm --ranks 2 --threads 1 > /dev/null || fail "--emit slurm --ranks 2"
bash -n slurm/slurm.sh || fail "slurm.sh is not valid bash"
grep -qx "#SBATCH --ntasks=2" slurm/slurm.sh || fail "no --ntasks=2 directive"
grep -q "exec srun " slurm/slurm.sh || fail "the tasks are not started with srun"
for k in 0 1; do
  PATH="$work/bin:$PATH" SLURM_ARRAY_TASK_ID=$k SLURM_NTASKS=2 SLURM_CPUS_PER_TASK=1 bash slurm/slurm.sh \
    || fail "array task $k"
  grep -q "2 ranks x 1 thread" slurm/*/log.txt || fail "array task $k did not run on 2 ranks"
done
"$mpi" sweep "${args[@]}" -o slurm --summary > /dev/null || fail "--summary"
cmp <(cut -d, -f3-5,7- local/summary.csv) <(cut -d, -f3-5,7- slurm/summary.csv) \
  || fail "the 2-rank Slurm cases differ from the local serial ones: $(cat slurm/summary.csv)"
echo "slurm array of 2 cases x 2 ranks (srun): the serial sweep's results"
