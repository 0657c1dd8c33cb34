#!/usr/bin/env bash
# The ctest bench_slurm_array: starts a private single-node Slurm (munged, slurmctld, slurmd as
# background processes with their own key, config, state, spool, logs and ports), runs a small
# sweep through tools/bench/slurm/submit as 4 shards and a merge, and checks that the merged CSV
# and summary equal the one-machine run's byte for byte; then that a failing shard stops the
# merge and is named. Exit 77 (ctest: skipped) when Slurm cannot start here, saying why.
#
#   test_slurm.sh ALOFT_BENCH WORK
# environment: ALOFT_SLURM_PORT (slurmctld's port, default 16817; slurmd's is the next one);
# ALOFT_SLURM_SHARDS and ALOFT_SLURM_FLAGS (space-separated) replace the sweep, to time another
# (docs/cluster.md's figures).
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
me=bench_slurm_array
[ $# -eq 2 ] || { echo "usage: $0 ALOFT_BENCH WORK" >&2; exit 2; }
bench="$1" work="$2"
port="${ALOFT_SLURM_PORT:-16817}"
# The sweep: 8 worlds of 20 s, two planners (16 episodes, a few seconds), 4 shards.
flags=(--worlds 8 --seed0 3 --duration 20 --sweep "planner=aloft,greedy" -q --json)
episodes=16
shards="${ALOFT_SLURM_SHARDS:-4}"
if [ -n "${ALOFT_SLURM_FLAGS:-}" ]; then
  read -r -a flags <<<"$ALOFT_SLURM_FLAGS"
  episodes=""
fi

fail() {
  echo "$me: FAIL: $*" >&2
  exit 1
}
skip() {
  echo "$me: SKIPPED: $*" >&2
  exit 77
}

[ -x "$bench" ] || fail "$bench: no aloft-bench"
work="$(realpath -m "$work")"
slurm="$work/slurm"  # the daemons' private files
# This Slurm's job-step daemons (slurmstepd, one per running job, detached from slurmd): those
# with a file open under $slurm (slurmd.log, the spool).
our_stepds() {
  local proc fd
  for proc in /proc/[0-9]*; do
    [ "$(cat "$proc/comm" 2>/dev/null)" = slurmstepd ] || continue
    for fd in "$proc"/fd/*; do
      if [[ "$(readlink "$fd" 2>/dev/null)" == "$slurm/"* ]]; then
        echo "${proc#/proc/}"
        break
      fi
    done
  done
}
# Daemons left by an earlier run of this test that was killed (SIGKILL skips the trap): found by
# their pid files in WORK (and the steps by their files), ended before WORK is emptied.
for pid_file in "$slurm"/{slurmd.pid,slurmctld.pid,munge-key/munged.pid}; do
  pid="$(cat "$pid_file" 2>/dev/null)" || continue
  case "$(cat "/proc/$pid/comm" 2>/dev/null)" in
    slurmd | slurmctld | munged) kill "$pid" 2>/dev/null && sleep 1 ;;
  esac
done
for pid in $(our_stepds); do kill -9 "$pid" 2>/dev/null || true; done
rm -rf "$work"
mkdir -p "$work" || fail "$work: cannot create it"

# submit's refusals, which need no Slurm: exit 2 and a message naming the fault.
expect_refusal() {  # regex submit-args...
  local regex="$1" out status
  shift
  out="$("$@" 2>&1)"
  status=$?
  [ $status -eq 2 ] || fail "$* exited $status, expected 2: $out"
  grep -qE -- "$regex" <<<"$out" || fail "$*: expected /$regex/ in: $out"
}
expect_refusal "N '0' is not a number of shards" \
  "$here/submit" --bench "$bench" 0 "$work/r" -- --worlds 2
expect_refusal "N 'four' is not" "$here/submit" --bench "$bench" four "$work/r" -- --worlds 2
expect_refusal "no aloft-bench at '/nonexistent/aloft-bench'" \
  "$here/submit" --bench /nonexistent/aloft-bench 2 "$work/r" -- --worlds 2
expect_refusal "may not contain --shard" \
  "$here/submit" --bench "$bench" 2 "$work/r" -- --worlds 2 --shard 0/2
expect_refusal "no BENCH_FLAGS" "$here/submit" --bench "$bench" 2 "$work/r"
expect_refusal "unknown option '--bogus'" "$here/submit" --bogus 2 "$work/r" -- --worlds 2
# No sbatch on PATH (only what submit needs before it looks for sbatch).
mkdir -p "$work/no-slurm-bin"
for tool in dirname basename; do ln -sf "$(command -v $tool)" "$work/no-slurm-bin/$tool"; done
expect_refusal "sbatch not found" env PATH="$work/no-slurm-bin" "$(command -v bash)" \
  "$here/submit" --bench "$bench" 2 "$work/r" -- --worlds 2
help="$("$here/submit" --help)" && grep -q "usage: tools/bench/slurm/submit" <<<"$help" ||
  fail "submit --help"
[ "$(id -u)" -eq 0 ] || skip "not root: the private Slurm runs its daemons as root (SlurmUser=root)"
missing=()
for program in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scancel scontrol; do
  command -v "$program" >/dev/null || missing+=("$program")
done
[ ${#missing[@]} -eq 0 ] || skip "${missing[*]} not installed" \
  "(Debian: apt-get install munge slurmctld slurmd slurm-client; tools/aloft setup does)"

mkdir -p "$slurm/munge" "$slurm/munge-key" "$slurm/state" "$slurm/spool"
chmod 0700 "$slurm/munge-key"
chmod 0755 "$slurm/munge"  # the socket's folder: every user's clients reach munged there

pids=()
no_steps() { [ -z "$(our_stepds)" ]; }
no_jobs() { [ -z "$(squeue -h -o %i 2>/dev/null)" ]; }
cleanup() {
  # Jobs first, while the daemons still answer (a step reports its end to slurmd and slurmctld
  # through munge before it exits), then the daemons, newest first, then any step left.
  if [ -f "$slurm/slurm.conf" ] && [ ${#pids[@]} -ge 2 ]; then
    SLURM_CONF="$slurm/slurm.conf" timeout 10 scancel --quiet -u root 2>/dev/null || true
    SLURM_CONF="$slurm/slurm.conf" wait_for 20 - no_jobs || true
    wait_for 20 - no_steps || true
  fi
  local i
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  for ((i = 0; i < 50; i++)); do
    local alive=0 pid
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.1
  done
  for pid in "${pids[@]}" $(our_stepds); do kill -9 "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT
trap 'exit 1' INT TERM

cannot_start() {  # what daemon: says what, with the end of the daemon's log
  echo "$me: SKIPPED: Slurm cannot start here: $1" >&2
  local file="$slurm/$2.log"
  [ -s "$file" ] || file="$slurm/$2.stderr"  # not yet logging: a bad option or config
  if [ -s "$file" ]; then
    echo "  the end of $file:" >&2
    tail -n 20 "$file" | sed 's/^/    /' >&2
  fi
  exit 77
}

# Waits (0.2 s steps, at most SECONDS) for the command to succeed; gives up early when the
# process PID (- for none) has ended.
wait_for() {  # seconds pid command...
  local steps=$(($1 * 5)) pid="$2"
  shift 2
  while ! "$@" >/dev/null 2>&1; do
    steps=$((steps - 1))
    [ $steps -gt 0 ] || return 1
    if [ "$pid" != - ] && ! kill -0 "$pid" 2>/dev/null; then return 1; fi
    sleep 0.2
  done
}
exited() {  # pid: " (it has exited)" when the process has ended
  kill -0 "$1" 2>/dev/null || echo " (it has exited)"
}

# munge: a private key and socket (Slurm reaches it through AuthInfo=socket=...).
dd if=/dev/urandom of="$slurm/munge-key/munge.key" bs=1024 count=1 status=none
chmod 0400 "$slurm/munge-key/munge.key"
socket="$slurm/munge/munge.socket"
munged -F --force --key-file="$slurm/munge-key/munge.key" --socket="$socket" \
  --pid-file="$slurm/munge-key/munged.pid" --log-file="$slurm/munged.log" \
  --seed-file="$slurm/munge-key/munged.seed" >"$slurm/munged.stderr" 2>&1 &
pids+=($!)
munge_works() { munge -S "$socket" -n | unmunge -S "$socket"; }
wait_for 10 "${pids[-1]}" munge_works ||
  cannot_start "munged did not answer on $socket within 10 s$(exited "${pids[-1]}")" munged

# slurm.conf: this host as the controller and the one node, its CPUs as slurmd -C sees them.
node_line="$(slurmd -C 2>/dev/null | grep '^NodeName=')" ||
  cannot_start "slurmd -C printed no NodeName line" slurmd
host="${node_line#NodeName=}"
host="${host%% *}"  # the name slurmd will register as
cpus='CPUs=[0-9]+ Boards=[0-9]+ SocketsPerBoard=[0-9]+ CoresPerSocket=[0-9]+ ThreadsPerCore=[0-9]+'
topology="$(echo "$node_line" | grep -oE "$cpus")" ||
  topology="$(echo "$node_line" | grep -o 'CPUs=[0-9]*')"
cat >"$slurm/slurm.conf" <<CONF
# A private single-node Slurm for the ctest bench_slurm_array (tools/bench/slurm/test_slurm.sh).
ClusterName=aloft-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$slurm/state
SlurmdSpoolDir=$slurm/spool
SlurmctldPidFile=$slurm/slurmctld.pid
SlurmdPidFile=$slurm/slurmd.pid
SlurmctldLogFile=$slurm/slurmctld.log
SlurmdLogFile=$slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
SlurmdTimeout=30
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 $topology State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$slurm/slurm.conf"
unset SLURM_JOB_ID SLURM_ARRAY_JOB_ID  # when this test itself runs inside a Slurm job

slurmctld -D -i -f "$SLURM_CONF" >"$slurm/slurmctld.stderr" 2>&1 &
pids+=($!)
wait_for 30 "${pids[-1]}" scontrol ping ||
  cannot_start "slurmctld did not answer on port $port within 30 s$(exited "${pids[-1]}")" slurmctld
slurmd -D -f "$SLURM_CONF" >"$slurm/slurmd.stderr" 2>&1 &
pids+=($!)
node_idle() { sinfo -h -n "$host" -o %t | grep -qx idle; }
if ! wait_for 60 "${pids[-1]}" node_idle; then
  echo "$me: node $host: $(sinfo -h -n "$host" -o '%t, reason: %E' 2>&1)" >&2
  echo "  the end of $slurm/slurmctld.log:" >&2
  tail -n 10 "$slurm/slurmctld.log" | sed 's/^/    /' >&2
  cannot_start "node $host not idle within 60 s$(exited "${pids[-1]}")" slurmd
fi
echo "$me: private Slurm up: $(sinfo -h -o '%P %D %t %c CPUs') (port $port)"

# The sweep through Slurm, then on one machine.
start=$SECONDS
"$here/submit" --bench "$bench" --wait 180 "$shards" "$work/sweep" -- "${flags[@]}" \
  >"$work/submit.out" 2>&1
status=$?
cat "$work/submit.out"
if [ $status -ne 0 ]; then
  for log in "$work"/sweep/logs/*.out; do echo "--- $log"; tail -n 5 "$log"; done
  tail -n 20 "$slurm/slurmctld.log"
  fail "submit exited $status"
fi
echo "$me: $shards shards and the merge through Slurm: $((SECONDS - start)) s"
start=$SECONDS
timeout 180 "$bench" "${flags[@]}" --csv "$work/one.csv" >"$work/one.out" ||
  fail "the one-machine run failed"
echo "$me: the same sweep on one machine: $((SECONDS - start)) s"
cmp "$work/one.csv" "$work/sweep/merged.csv" ||
  fail "the merged CSV differs from the one-machine run's" \
    "(diff $work/one.csv $work/sweep/merged.csv)"
cmp "$work/one.out" "$work/sweep/summary.md" ||
  fail "the merged summary differs from the one-machine run's" \
    "(diff $work/one.out $work/sweep/summary.md)"
rows=$(($(wc -l <"$work/one.csv") - 1))
[ -z "$episodes" ] || [ $rows -eq "$episodes" ] ||
  fail "expected $episodes episodes, the CSV has $rows rows"
echo "$me: merged CSV ($rows episodes) and summary equal the one-machine run's byte for byte"
"$here/submit" --status "$work/sweep" >"$work/status.out" 2>&1 ||
  fail "submit --status of the merged sweep: $(cat "$work/status.out")"
expect_refusal "holds an earlier run" "$here/submit" --bench "$bench" 2 "$work/sweep" -- --worlds 2

# A failing shard: shard 1/2 of a bench that refuses it; the merge must not run and submit names it.
cat >"$work/failing-bench" <<FAKE
#!/usr/bin/env bash
for arg in "\$@"; do [ "\$arg" = 1/2 ] && { echo "refusing shard 1/2" >&2; exit 3; }; done
exec "$bench" "\$@"
FAKE
chmod +x "$work/failing-bench"
"$here/submit" --bench "$work/failing-bench" --wait 90 2 "$work/failing" -- "${flags[@]}" \
  >"$work/failing.out" 2>&1
status=$?
cat "$work/failing.out"
[ $status -eq 1 ] || fail "submit with a failing shard exited $status, expected 1"
grep -q "shard 1/2 failed with status 3" "$work/failing.out" ||
  fail "submit did not name the failed shard"
grep -q "not merged" "$work/failing.out" || fail "submit did not say the merge did not run"
[ ! -e "$work/failing/merged.csv" ] || fail "a merged.csv despite a failed shard"
[ "$(cat "$work/failing/shard-0.status")" = 0 ] ||
  fail "shard 0/2 of the failing run did not succeed"
"$here/submit" --status "$work/failing" >"$work/failing-status.out" 2>&1
status=$?
[ $status -eq 1 ] && grep -q "shard 1/2 failed" "$work/failing-status.out" ||
  fail "submit --status of the failed sweep exited $status: $(cat "$work/failing-status.out")"
echo "$me: a failed shard stops the merge and is named"
echo "$me: PASS"
