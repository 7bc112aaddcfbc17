#!/bin/bash
#SBATCH --job-name=mexi-sweep
#SBATCH --array=0-15
#SBATCH --cpus-per-task=4
#SBATCH --mem=4G
#SBATCH --time=00:30:00
#SBATCH --output=logs/mexi-%A_%a.out
# A sweep as a Slurm job array (docs/batch.md): array task i of N runs the runs k of the list
# with k % N == i. From the repository root, with build/mexi built:
#   mkdir -p logs && sbatch tools/sweep.sbatch
# Options given to sbatch override the lines above (--array=0-3, --cpus-per-task=2, ...);
# MEXI_SWEEP_SCENARIOS, MEXI_SWEEP_SEEDS and MEXI_SWEEP_OUT choose what runs and where.
set -euo pipefail
cd "$SLURM_SUBMIT_DIR"
read -ra scenarios <<< "${MEXI_SWEEP_SCENARIOS:-$(echo scenarios/*.yaml)}"
build/mexi batch "${scenarios[@]}" --seeds "${MEXI_SWEEP_SEEDS:-8}" \
    --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --jobs "$SLURM_CPUS_PER_TASK" \
    --out "${MEXI_SWEEP_OUT:-out/sweep_$SLURM_ARRAY_JOB_ID}"
