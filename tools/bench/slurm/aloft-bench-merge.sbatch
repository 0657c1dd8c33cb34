#!/usr/bin/env bash
# The merge of an aloft-bench sweep run as a Slurm job array (aloft-bench-array.sbatch): checks
# that every shard 0..N-1 finished with status 0, then runs
# `aloft-bench --merge OUT/shard-0.csv ... OUT/shard-(N-1).csv --csv OUT/merged.csv` (shards in
# shard order) and keeps its summary (what the one-machine run prints) in OUT/summary.md.
# tools/bench/slurm/submit submits it with --dependency=afterok on the array; docs/cluster.md.
#
#   sbatch --dependency=afterok:ARRAY_JOB aloft-bench-merge.sbatch BENCH OUT N [--json]
#SBATCH --job-name=aloft-bench-merge
#SBATCH --cpus-per-task=1
set -uo pipefail

me=aloft-bench-merge
usage() {
  cat <<'USAGE'
usage: sbatch --dependency=afterok:ARRAY_JOB aloft-bench-merge.sbatch BENCH OUT N [--json]
Merges OUT/shard-0.csv .. OUT/shard-(N-1).csv (each with status 0 in OUT/shard-K.status) into
OUT/merged.csv, its summary in OUT/summary.md (and on stdout); writes its own exit status to
OUT/merge.status. Normally submitted by tools/bench/slurm/submit. Runs outside Slurm as well.
USAGE
}
case "${1:-}" in -h | --help) usage; exit 0 ;; esac
[ $# -ge 3 ] || { usage >&2; exit 2; }
bench="$1" out="$2" n="$3"
shift 3

finish() {  # status message...
  local status="$1"
  shift
  [ $# -gt 0 ] && echo "$me: $*" >&2
  echo "$status" >"$out/merge.status.part" && mv -f "$out/merge.status.part" "$out/merge.status"
  exit "$status"
}

[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "$me: N '$n' is not a positive integer" >&2; exit 2; }
[ -d "$out" ] || { echo "$me: $out: no such folder on $(hostname)" >&2; exit 2; }
rm -f "$out/merge.status"
[ -x "$bench" ] || finish 2 "$bench: not an executable on $(hostname)"

files=()
failed=()
for ((k = 0; k < n; k++)); do
  status="$(cat "$out/shard-$k.status" 2>/dev/null)"
  if [ -z "$status" ]; then
    failed+=("shard $k/$n left no status (not run, or killed): see $out/logs/shard-$k.out")
  elif [ "$status" != 0 ]; then
    failed+=("shard $k/$n failed with status $status: see $out/logs/shard-$k.out")
  elif [ ! -f "$out/shard-$k.csv" ]; then
    failed+=("shard $k/$n: status 0 but no $out/shard-$k.csv")
  else
    files+=("$out/shard-$k.csv")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  for line in "${failed[@]}"; do echo "$me: $line" >&2; done
  finish 1 "not merged: ${#failed[@]} of $n shards failed"
fi

"$bench" --merge "${files[@]}" --csv "$out/merged.csv.part" "$@" >"$out/summary.md.part"
status=$?
if [ $status -ne 0 ]; then
  rm -f "$out/merged.csv.part" "$out/summary.md.part"
  finish $status "aloft-bench --merge exited with status $status"
fi
mv -f "$out/merged.csv.part" "$out/merged.csv"
mv -f "$out/summary.md.part" "$out/summary.md"
cat "$out/summary.md"
echo "$me: merged $n shards: $out/merged.csv, summary $out/summary.md" >&2
finish 0
