#!/bin/bash
# The merge of report.sbatch's shards (docs/report/scale-out.md), submitted to wait for them:
#   sbatch --dependency=afterok:$jid tools/slurm/merge.sbatch
# It merges every shard CSV in $TEXMAP_OUT/report-shards into $TEXMAP_OUT/report (report.csv
# with the Pareto front, report.md) and draws the plots; bench merge refuses shards of two
# different sweeps and names the points missing, so start each sweep in an empty folder. The
# same environment as report.sbatch (TEXMAP_ROOT, TEXMAP_BUILD, TEXMAP_OUT); TEXMAP_REPORT_PLOTS=0
# leaves the plots out.
#SBATCH --job-name=texmap-report-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:10:00
#SBATCH --output=out/slurm/merge-%j.log
set -euo pipefail
root="${TEXMAP_ROOT:-$SLURM_SUBMIT_DIR}"
build="${TEXMAP_BUILD:-$root/build}"
out="${TEXMAP_OUT:-out}"
shopt -s nullglob
shards=("$out"/report-shards/report-shard-*-of-*.csv)
"$build/texmap" bench merge "${shards[@]}" --out "$out/report"
if [ "${TEXMAP_REPORT_PLOTS:-1}" != 0 ]; then
  /usr/bin/python3 "$root/tools/plot_report.py" "$out/report/report.csv"
fi
