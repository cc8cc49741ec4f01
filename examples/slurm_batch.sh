#!/usr/bin/env bash
# A Slurm job array over a dataset: each array task plans its own shard of the
# meshes (grasp batch reads SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT itself)
# into its own JSON Lines file. A preempted task (SIGTERM) leaves only complete
# records; --requeue plus --resume completes it when Slurm runs it again.
#
#   sbatch --array=0-31 examples/slurm_batch.sh /data/ycb results
#   cat results/part-*.jsonl > results/all.jsonl      # merge when all are done
#
#SBATCH --job-name=grasp-batch
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=grasp-batch-%A_%a.log
set -euo pipefail
dataset=${1:?usage: slurm_batch.sh DATASET_DIR OUT_DIR}
out=${2:?usage: slurm_batch.sh DATASET_DIR OUT_DIR}
mkdir -p "$out"
# Threads default to SLURM_CPUS_PER_TASK under Slurm.
exec grasp batch "$dataset" -o "$out/part-${SLURM_ARRAY_TASK_ID}.jsonl" --resume \
  --summary "$out/summary-${SLURM_ARRAY_TASK_ID}.json" --progress jsonl
