#!/bin/bash
# One shard of `texmap bench report` per array task (docs/report/scale-out.md). Submit from a
# built checkout, with the merge (merge.sbatch) held until every task has ended well:
#   mkdir -p out/slurm &&
#   jid=$(sbatch --parsable tools/slurm/report.sbatch) &&
#   sbatch --dependency=afterok:$jid tools/slurm/merge.sbatch
# The array's size is the number of shards: sbatch --array=0-3 for four (the ids must run from 0,
# one per shard). sbatch's own options (--cpus-per-task, --mem, --time, --output, --partition)
# override the lines below; the environment, which sbatch passes on to the job, the rest:
#   TEXMAP_ROOT          the checkout (default: the folder sbatch was run in)
#   TEXMAP_BUILD         where texmap was built (default: $TEXMAP_ROOT/build)
#   TEXMAP_OUT           the output folder (default: out): the shards go to $TEXMAP_OUT/report-shards
#   TEXMAP_REPORT_ARGS   more options for bench report, split at spaces: scene files, --knobs,
#                        --size, --short (default: none, the whole sweep of assets/scenes)
#   TEXMAP_REPORT_KNOBS  only these knobs, comma-separated (their names hold spaces: "spp,lod bias")
#   TEXMAP_REFERENCE_CACHE  the reference cache (default: $TEXMAP_OUT/reference-cache); on a
#                        shared file system the shards reuse each other's references
# A task that is killed (time limit, node failure) and run again (sbatch --requeue, or the same
# submission) resumes its shard: the points it finished are in its .partial CSV.
#SBATCH --job-name=texmap-report
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=00:20:00
#SBATCH --output=out/slurm/report-%A_%a.log
set -euo pipefail
root="${TEXMAP_ROOT:-$SLURM_SUBMIT_DIR}"
build="${TEXMAP_BUILD:-$root/build}"
out="${TEXMAP_OUT:-out}"
if [ "${SLURM_ARRAY_TASK_MIN:-}" != 0 ]; then
  echo "report.sbatch: submit it as an array from 0 (sbatch --array=0-N), one task per shard" >&2
  exit 2
fi
shards=$((SLURM_ARRAY_TASK_MAX + 1))
if [ "$SLURM_ARRAY_TASK_COUNT" != "$shards" ]; then
  echo "report.sbatch: the array must hold every id 0-$SLURM_ARRAY_TASK_MAX (one per shard)" >&2
  exit 2
fi
export LP_NUM_THREADS="${SLURM_CPUS_PER_TASK:-1}"  # lavapipe's threads: the task's CPUs
export TEXMAP_REFERENCE_CACHE="${TEXMAP_REFERENCE_CACHE:-$PWD/$out/reference-cache}"
read -ra extra <<<"${TEXMAP_REPORT_ARGS:-}"
if [ -n "${TEXMAP_REPORT_KNOBS:-}" ]; then extra+=(--knobs "$TEXMAP_REPORT_KNOBS"); fi
"$build/texmap" bench report "${extra[@]}" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --out "$out/report-shards"
