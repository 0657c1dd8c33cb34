#!/usr/bin/env bash
# One shard of an aloft-bench sweep, as one task of a Slurm job array: task K of an array of N
# (--array=0-(N-1)) runs `aloft-bench FLAGS --shard K/N --csv OUT/shard-K.csv` and records its exit
# status in OUT/shard-K.status. tools/bench/slurm/submit submits it (and the merge after it);
# docs/cluster.md explains the whole.
#
#   sbatch --array=0-3 --output=OUT/logs/shard-%a.out aloft-bench-array.sbatch BENCH OUT FLAGS...
#
# The #SBATCH lines are defaults; sbatch's own options (submit --sbatch ...) override them.
#SBATCH --job-name=aloft-bench
#SBATCH --cpus-per-task=1
set -uo pipefail

me=aloft-bench-array
usage() {
  cat <<'USAGE'
usage: sbatch --array=0-(N-1) aloft-bench-array.sbatch BENCH OUT FLAGS...
Array task K of N runs  BENCH FLAGS --shard K/N --csv OUT/shard-K.csv  and writes its exit status
to OUT/shard-K.status (0: the CSV is complete). Without --jobs in FLAGS it adds
--jobs $SLURM_CPUS_PER_TASK. Normally submitted by tools/bench/slurm/submit.
USAGE
}
case "${1:-}" in -h | --help) usage; exit 0 ;; esac
[ $# -ge 2 ] || { usage >&2; exit 2; }
bench="$1" out="$2"
shift 2

fail() {
  echo "$me: $*" >&2
  exit 2
}

[ -n "${SLURM_ARRAY_TASK_ID:-}" ] && [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] ||
  fail "not a task of a job array (no SLURM_ARRAY_TASK_ID/COUNT):" \
    "submit with sbatch --array=0-(N-1)"
k="$SLURM_ARRAY_TASK_ID" n="$SLURM_ARRAY_TASK_COUNT"
# Shard K/N needs the tasks 0..N-1, each once: --array=1-4 or 0-6:2 would skip or repeat episodes.
[ "${SLURM_ARRAY_TASK_MIN:-0}" = 0 ] && [ "${SLURM_ARRAY_TASK_MAX:-}" = $((n - 1)) ] ||
  fail "the array must be 0-$((n - 1))" \
    "(it is ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} with $n tasks)"
[ -x "$bench" ] || fail "$bench: not an executable on $(hostname) (is it on a shared filesystem?)"
[ -d "$out" ] || fail "$out: no such folder on $(hostname) (is it on a shared filesystem?)"

flags=("$@")
has_jobs=0
for flag in "${flags[@]}"; do
  case "$flag" in --jobs | --jobs=*) has_jobs=1 ;; esac
done
[ $has_jobs = 1 ] || flags+=(--jobs "${SLURM_CPUS_PER_TASK:-1}")

csv="$out/shard-$k.csv"
status_file="$out/shard-$k.status"
rm -f "$csv" "$status_file"  # a requeued task starts clean
# Slurm ends a task (time limit, scancel) with SIGTERM to all its processes: note it and let the
# bench's exit status (143) be recorded.
trap 'echo "$me: shard $k/$n: terminated by Slurm (time limit or scancel)" >&2' TERM

echo "$me: shard $k/$n on $(hostname): $bench ${flags[*]} --shard $k/$n --csv $csv" >&2
# The CSV is written under another name and renamed only on success: shard-K.csv is complete or
# absent, never half-written.
"$bench" "${flags[@]}" --shard "$k/$n" --csv "$csv.part" &
wait $! 2>/dev/null
status=$?
while [ $status -gt 128 ] && kill -0 $! 2>/dev/null; do  # the trap interrupted wait
  wait $! 2>/dev/null
  status=$?
done
if [ $status -eq 0 ]; then
  mv -f "$csv.part" "$csv"
else
  rm -f "$csv.part"
  echo "$me: shard $k/$n: aloft-bench exited with status $status" >&2
fi
echo "$status" >"$status_file.part" && mv -f "$status_file.part" "$status_file"
exit $status
