#!/usr/bin/env bash
# The campaign command end to end: a campaign killed (SIGKILL, Ctrl-C, SIGTERM) and rerun completes
# with the summary of an uninterrupted one; with MPI, `mpirun -np 2` gives the rows and summary
# of --jobs 1.  Usage: campaign_cli_test.sh ORBITANK SPEC WORKDIR [mpi]
set -euo pipefail
bin=$1; spec=$2; work=$3; mpi=${4:-}
rm -rf "$work"; mkdir -p "$work"
# The rows without their wall time (the one field a rerun changes), by index.
rows() { sed 's/"wall_time":[^,]*,//' "$1/runs.jsonl" | sort; }
same() {
  cmp "$1/summary.json" "$2/summary.json" || { echo "summary differs: $1 $2"; exit 1; }
  diff <(rows "$1") <(rows "$2") >/dev/null || { echo "rows differ: $1 $2"; exit 1; }
}
slow=(--set duration=0.4 -q --no-plots)

"$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/ref"

# SIGKILL once two runs are logged, then rerun.
"$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/killed" &
pid=$!
for _ in $(seq 1 600); do
  [[ -f "$work/killed/runs.jsonl" ]] && (( $(wc -l < "$work/killed/runs.jsonl") >= 2 )) && break
  sleep 0.05
done
kill -9 "$pid"; wait "$pid" || true
done_before=$(wc -l < "$work/killed/runs.jsonl")
(( done_before >= 2 && done_before < 8 )) || { echo "kill came too late ($done_before rows)"; exit 1; }
"$bin" campaign "$spec" "${slow[@]}" -j 2 -o "$work/killed"
same "$work/ref" "$work/killed"

# Ctrl-C: exit code 130, valid files, then the rerun completes.
"$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/int" &
pid=$!
for _ in $(seq 1 600); do
  [[ -f "$work/int/runs.jsonl" ]] && (( $(wc -l < "$work/int/runs.jsonl") >= 1 )) && break
  sleep 0.05
done
kill -INT "$pid"
rc=0; wait "$pid" || rc=$?
[[ $rc == 130 || $rc == 0 ]] || { echo "Ctrl-C: exit code $rc"; exit 1; }
"$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/int"
same "$work/ref" "$work/int"

# SIGTERM (a batch scheduler's stop): the same, with exit code 143.
"$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/term" &
pid=$!
for _ in $(seq 1 600); do
  [[ -f "$work/term/runs.jsonl" ]] && (( $(wc -l < "$work/term/runs.jsonl") >= 1 )) && break
  sleep 0.05
done
kill -TERM "$pid"
rc=0; wait "$pid" || rc=$?
[[ $rc == 143 || $rc == 0 ]] || { echo "SIGTERM: exit code $rc"; exit 1; }
if [[ $rc == 143 ]]; then
  [[ -f "$work/term/runs.csv" ]] || { echo "SIGTERM: no runs.csv written"; exit 1; }
fi
"$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/term"
same "$work/ref" "$work/term"

# require: exit 2 when the runs do not demonstrate it (8 of 8 passed: >= 0.75 at 90 %), 0 when
# they do; a malformed value is bad input (1). The summary says which.
rc=0; "$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/ref" --require 0.99@0.9 || rc=$?
[[ $rc == 2 ]] || { echo "require 0.99: exit code $rc, expected 2"; exit 1; }
grep -q '"met": false' "$work/ref/summary.json" || { echo "require 0.99: not in summary"; exit 1; }
rc=0; "$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/ref" --require 0.7 || rc=$?
[[ $rc == 0 ]] || { echo "require 0.7: exit code $rc, expected 0"; exit 1; }
rc=0; "$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/ref" --require 1.5 2>/dev/null || rc=$?
[[ $rc == 1 ]] || { echo "require 1.5: exit code $rc, expected 1"; exit 1; }
# Shards do not judge; their merge does (the shards' spec.yaml carries the requirement).
for i in 0 1; do
  "$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/shard$i" --shard $i/2 --require 0.99
done
rc=0; "$bin" campaign merge "$work/shard0" "$work/shard1" -o "$work/merged" --no-plots \
  >/dev/null || rc=$?
[[ $rc == 2 ]] || { echo "merge with require 0.99: exit code $rc, expected 2"; exit 1; }
"$bin" campaign "$spec" "${slow[@]}" -j 1 -o "$work/ref" >/dev/null  # back to no requirement

if [[ "$mpi" == mpi ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  mpirun --oversubscribe -np 2 "$bin" campaign "$spec" "${slow[@]}" -o "$work/mpi"
  grep -q '"mpi_ranks": 2' "$work/mpi/timing.json" || { echo "not run on 2 ranks"; exit 1; }
  same "$work/ref" "$work/mpi"
fi
echo "campaign CLI: kill/Ctrl-C resume${mpi:+ and mpirun -np 2}: same summary and rows"
