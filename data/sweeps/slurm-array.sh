#!/bin/bash
# A sweep as a Slurm job array: each task runs one share of the runs, a last job writes the
# tables once every task is done. Submit from the directory that holds the sweep file:
#
#   jobid=$(sbatch --parsable data/sweeps/slurm-array.sh data/sweeps/wt.ini wt)
#   sbatch --dependency=afterany:$jobid --wrap "rheo-sweep data/sweeps/wt.ini -o wt --merge"
#
# A task that hit its time limit, or failed, is resubmitted as it was (sbatch --array=K ...):
# it redoes only its unfinished runs. DIR must be on a file system every node sees.
#SBATCH --job-name=rheo-sweep
#SBATCH --array=1-8            # 8 shares; any number up to the number of runs
#SBATCH --cpus-per-task=4      # runs at once in each task (--jobs)
#SBATCH --time=01:00:00        # a 48 h WT run takes about 2 s on one core
#SBATCH --output=rheo-sweep-%A_%a.log
set -euo pipefail
sweep=${1:?usage: sbatch slurm-array.sh SWEEP.ini DIR}
dir=${2:?usage: sbatch slurm-array.sh SWEEP.ini DIR}
rheo-sweep "$sweep" -o "$dir" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
