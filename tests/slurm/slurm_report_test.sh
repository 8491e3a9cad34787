#!/usr/bin/env bash
# The report's Slurm array run for real (issue 25, part 3; docs/report/scale-out.md): a one-node
# Slurm on localhost, all of it in a temporary folder (munge with its own key and socket,
# slurmctld and slurmd with a slurm.conf written for this machine and ports of their own), then
# the repository's tools/slurm/report.sbatch submitted as a two-task array with
# tools/slurm/merge.sbatch held on it (--dependency=afterok), and the merged report compared with
# a one-machine run of the same short report. Every daemon it started is stopped on the way out,
# failure included. Exit 77 (ctest: skipped) with the reason where Slurm is not installed or its
# daemons cannot run here.
#   tests/slurm/slurm_report_test.sh SOURCE_DIR TEXMAP_EXECUTABLE
set -euo pipefail

src="$(cd "$1" && pwd)"
texmap="$2"
skip() {
  echo "skipped: $*"
  exit 77
}

for tool in munged mungekey slurmctld slurmd sbatch scontrol squeue scancel sinfo python3; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (tools/setup.sh installs slurm-wlm and munge)"
done

tmp="$(mktemp -d "${TMPDIR:-/tmp}/texmap-slurm.XXXXXX")"
daemons=()  # "name pid" of each daemon started here
jobs_submitted=()

stop_everything() {
  local status=$?
  set +e
  if ((${#jobs_submitted[@]} > 0)); then scancel "${jobs_submitted[@]}" 2>/dev/null; fi
  # slurmd, then slurmctld, then munged: the reverse of their start.
  local i name pid
  for ((i = ${#daemons[@]} - 1; i >= 0; --i)); do
    read -r name pid <<<"${daemons[$i]}"
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && { echo "$name ($pid) did not stop: SIGKILL"; kill -9 "$pid"; }
    wait "$pid" 2>/dev/null
  done
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    echo "--- logs (kept in $tmp) ---"
    tail -n 20 "$tmp"/log/* "$tmp"/work/out/slurm/* 2>/dev/null
  else
    rm -rf "$tmp"
  fi
  exit "$status"
}
trap stop_everything EXIT

mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/work/out/slurm"
chmod 700 "$tmp/munge"
# munged wants the folder of its socket traversable by everyone (clients of other users).
chmod 755 "$tmp"

# munge: a key of its own, its socket in the folder, nothing of the machine's /etc/munge used.
mungekey --create --keyfile="$tmp/munge/munge.key" >/dev/null
socket="$tmp/munge/munge.socket"
munged --foreground --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/log/munged.log" \
  --seed-file="$tmp/munge/munged.seed" >"$tmp/log/munged.out" 2>&1 &
daemons+=("munged $!")
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || skip "munged did not start: $(tail -n 3 "$tmp/log/munged.out")"

# Two free TCP ports (nothing answers on them) for slurmctld and slurmd.
free_port() {
  local port
  while :; do
    port=$((20000 + RANDOM % 20000))
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return; }
  done
}
ctld_port="$(free_port)"
slurmd_port="$(free_port)"
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port="$(free_port)"; done

# The node as slurmd sees this machine (its hostname, CPUs, sockets, cores, memory).
node="$(slurmd -C | head -n 1)"
host="$(hostname -s)"
user="$(id -un)"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=texmap-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
ReturnToService=2
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=texmap Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"

slurmctld -D -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
daemons+=("slurmctld $!")
slurmd -D -f "$SLURM_CONF" >"$tmp/log/slurmd.out" 2>&1 &
daemons+=("slurmd $!")
state=""
for _ in $(seq 60); do
  state="$(sinfo -h -o %T 2>/dev/null || true)"
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || skip "the one-node Slurm did not come up (node state \"$state\"):
$(tail -n 5 "$tmp/log/slurmctld.out" "$tmp/log/slurmd.out")"
echo "slurm: one node up ($host, ports $ctld_port and $slurmd_port, $(sinfo -V))"

# The short report: one scene, four knobs, their first and last points at 32x18 (8 points).
report_args="$src/assets/scenes/tiles.json --short --validate --size 32x18 --frames 1"
knobs="spp,tiles antialias,sphere mesh,shading"

# The repository's sbatch files themselves, from the work folder (their --output paths are
# relative to it), with the array's size and the resources given here.
cd "$tmp/work"
export TEXMAP_ROOT="$src" TEXMAP_BUILD="$(dirname "$texmap")" TEXMAP_OUT=out
export TEXMAP_REPORT_ARGS="$report_args" TEXMAP_REPORT_KNOBS="$knobs"
start=$SECONDS
array="$(sbatch --parsable --array=0-1 --cpus-per-task=1 --mem=1G --time=00:10:00 \
  "$src/tools/slurm/report.sbatch")"
jobs_submitted+=("$array")
merge="$(sbatch --parsable --dependency=afterok:"$array" --mem=1G --time=00:10:00 \
  "$src/tools/slurm/merge.sbatch")"
jobs_submitted+=("$merge")
echo "slurm: submitted array $array (2 shards) and merge $merge (afterok:$array)"

job_states() { scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort -u | tr '\n' ' '; }
merge_state=""
for _ in $(seq 600); do
  merge_state="$(job_states "$merge")"
  case "$merge_state" in
    "COMPLETED ") break ;;
    *FAILED* | *CANCELLED* | *TIMEOUT* | *OUT_OF_MEMORY*) break ;;
  esac
  case "$(job_states "$array")" in
    *FAILED* | *CANCELLED* | *TIMEOUT* | *OUT_OF_MEMORY* | *NODE_FAIL*) break ;;
  esac
  sleep 0.5
done
wall=$((SECONDS - start))
if [ "$merge_state" != "COMPLETED " ]; then
  echo "slurm: FAILED after $wall s: array $array: $(job_states "$array"), merge $merge: $merge_state"
  exit 1
fi

# The same short report on this machine in one run, with a cache of its own.
TEXMAP_REFERENCE_CACHE="$tmp/one-cache" "$texmap" bench report $report_args --knobs "$knobs" \
  --out "$tmp/one" >"$tmp/log/one-machine.out" 2>&1 ||
  { cat "$tmp/log/one-machine.out"; exit 1; }

# Equal in every column but the times (and the Pareto flag and shard, which follow from them and
# from the split).
python3 - "$tmp/work/out/report/report.csv" "$tmp/one/report.csv" <<'EOF'
import csv, sys
varying = {"gpu_ms", "gpu_ms_q1", "gpu_ms_q3", "gpu_ms_min", "gpu_ms_max", "wall_ms", "build_ms",
           "point_ms", "truth_ms", "pareto", "shard"}
merged, one = (list(csv.DictReader(open(p))) for p in sys.argv[1:3])
if len(merged) != len(one) or not one:
    sys.exit(f"slurm: the merged report has {len(merged)} rows, the one-machine run {len(one)}")
diffs = [(i, c, m[c], o[c]) for i, (m, o) in enumerate(zip(merged, one)) for c in o
         if c not in varying and m.get(c) != o[c]]
for i, c, m, o in diffs[:10]:
    print(f"row {i} column {c}: merged {m!r}, one machine {o!r}")
if diffs:
    sys.exit(f"slurm: {len(diffs)} fields differ")
print(f"slurm: the merged report's {len(one)} points equal the one-machine run's "
      f"(every column but the times)")
EOF
[ -f "$tmp/work/out/report/report.md" ] || { echo "slurm: the merge wrote no report.md"; exit 1; }
echo "slurm: result: passed; wall time $wall s from the submission to the end of the merge" \
  "(array of 2 shards, 8 points, and its dependent merge with the plots)"
