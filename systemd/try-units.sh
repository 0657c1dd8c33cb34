#!/usr/bin/env bash
# Runs aloftd.service and aloft-sim.service, sandbox and all, under a real systemd on a machine
# whose PID 1 is not systemd (a container or a VM like CI's): systemd boots as PID 1 of fresh PID,
# mount, UTS and IPC namespaces (root only; nothing outside them is touched, the network aside),
# loads the two units configured from systemd/*.service.in with their programs under a private
# /mnt/aloft, and a drop-in each that changes only the command line (a private LCM port, 5x) and
# sends the output to WORK/. aloft-sim flies SCENARIO on a bus signed with a fresh key (the
# units' LoadCredential=), aloftd flies it, then the script prints what the sandbox held (uid,
# capabilities, seccomp, no-new-privileges, memory cap, the watchdog), stops aloftd, and fails
# unless the episode finished, aloftd exited 0 on SIGTERM, and the watchdog never restarted it.
# Exits 77 (ctest's skip) where it cannot run: not root, no systemd, no namespaces.
#
#   sudo systemd/try-units.sh BUILD_DIR [SCENARIO] [WORK]
#   (SCENARIO: a name in config/scenarios, default default; WORK default /tmp/aloft-try-units)
set -euo pipefail

if [ "${1:-}" = "--inner" ]; then  # PID 1 of the new namespaces
  work="$2"
  # Private before (unshare's --propagation private), shared now within these namespaces only:
  # systemd needs shared mounts to give the services their namespaces and credentials.
  mount --make-rshared /
  mount -t tmpfs -o mode=755 tmpfs /run
  mount -t tmpfs -o mode=755 tmpfs /mnt  # not /tmp: the units have a private /tmp
  mkdir -p /run/systemd/system /mnt/aloft/bin /mnt/aloft/etc /mnt/aloft/share
  cp "$work/bin/aloftd" "$work/bin/aloft-sim" /mnt/aloft/bin/
  cp "$work/aloftd.yaml" /mnt/aloft/etc/aloftd.yaml
  cp -r "$work/scenarios" /mnt/aloft/share/
  install -m 0600 "$work/bus.key" /mnt/aloft/etc/bus.key
  cp -r "$work/units/." /run/systemd/system/
  mount --bind -o ro /proc/sys /proc/sys
  export container=aloft-try-units
  exec /lib/systemd/systemd --system --unit=aloft-try.target
fi

[ $# -ge 1 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "try-units: skipped: needs root (unshare, mount)" >&2; exit 77; }
build="$1" scenario="${2:-default}" work="${3:-/tmp/aloft-try-units}"
here="$(cd "$(dirname "$0")" && pwd)" root="$(cd "$(dirname "$0")/.." && pwd)"
[ -x /lib/systemd/systemd ] || { echo "try-units: skipped: no /lib/systemd/systemd" >&2; exit 77; }
unshare --pid --fork --mount true 2>/dev/null ||
  { echo "try-units: skipped: cannot make PID and mount namespaces here" >&2; exit 77; }

rm -rf "$work" && mkdir -p "$work/bin" "$work/units" "$work/log"
cp "$build/daemon/aloftd" "$build/tools/sim/aloft-sim" "$work/bin/"
cp "$root/config/default.yaml" "$work/aloftd.yaml"
cp -r "$root/config/scenarios" "$work/scenarios"
(umask 077; head -c 32 /dev/urandom > "$work/bus.key")
units="$work/units" url="udpm://239.255.76.67:7796?ttl=0"
for unit in aloftd aloft-sim; do
  sed -e 's|@ALOFT_UNIT_BINDIR@|/mnt/aloft/bin|; s|@ALOFT_UNIT_CONFDIR@|/mnt/aloft/etc|' \
      -e 's|@ALOFT_UNIT_SCENARIODIR@|/mnt/aloft/share/scenarios|' \
      "$here/$unit.service.in" > "$units/$unit.service"
  mkdir -p "$units/$unit.service.d"
done
cat > "$units/aloftd.service.d/try.conf" <<EOF
[Unit]
DefaultDependencies=no
[Service]
ExecStart=
ExecStart=/mnt/aloft/bin/aloftd --config /mnt/aloft/etc/aloftd.yaml \\
          --bus-key \${CREDENTIALS_DIRECTORY}/bus-key --time-scale 5 --lcm-url $url
StandardOutput=append:$work/log/aloftd.log
StandardError=append:$work/log/aloftd.log
EOF
cat > "$units/aloft-sim.service.d/try.conf" <<EOF
[Unit]
DefaultDependencies=no
[Service]
ExecStart=
ExecStart=/mnt/aloft/bin/aloft-sim --scenario /mnt/aloft/share/scenarios/$scenario.yaml --rate 5 \\
          --bus-key \${CREDENTIALS_DIRECTORY}/bus-key --lcm-url $url
StandardOutput=append:$work/log/aloft-sim.log
StandardError=append:$work/log/aloft-sim.log
EOF
# Nothing of the host's network configuration may start: the units' network targets are masked.
ln -s /dev/null "$units/network-online.target"
ln -s /dev/null "$units/network.target"
cat > "$units/aloft-try.target" <<EOF
[Unit]
DefaultDependencies=no
Wants=aloftd.service aloft-sim.service
EOF

unshare --pid --fork --mount --uts --ipc --propagation private --mount-proc \
  "$0" --inner "$work" >"$work/log/systemd.log" 2>&1 &
launcher=$!
pid1=""
for _ in $(seq 50); do
  pid1=$(pgrep -P "$launcher" -x systemd || true)
  [ -n "$pid1" ] && break
  sleep 0.2
done
if [ -z "$pid1" ]; then
  echo "try-units: systemd did not start" >&2
  cat "$work/log/systemd.log" >&2
  exit 1
fi
in_ns() { nsenter -t "$pid1" -m -p "$@"; }
stop_ns() { kill -s SIGRTMIN+4 "$pid1" 2>/dev/null || true; wait "$launcher" 2>/dev/null || true; }
trap stop_ns EXIT

failed=0
for _ in $(seq 600); do  # the episode, at most 5 minutes
  state=$(in_ns systemctl show aloft-sim -p ActiveState --value 2>/dev/null || echo activating)
  case "$state" in inactive|failed) break ;; esac
  sleep 0.5
done
daemon_pid=$(in_ns systemctl show aloftd -p MainPID --value)
if [ "$daemon_pid" = 0 ]; then
  echo "try-units: aloftd is not running under its unit; its log:" >&2
  tail -n 20 "$work/log/aloftd.log" >&2
  exit 1
fi
echo "aloftd in its sandbox (pid $daemon_pid in the namespace):"
in_ns grep -E '^(Uid|CapEff|CapBnd|NoNewPrivs|Seccomp|VmHWM|Threads):' "/proc/$daemon_pid/status" |
  sed 's/^/  /'
in_ns systemctl show aloftd -p ActiveState -p NRestarts -p MemoryMax -p WatchdogUSec \
  -p WatchdogTimestamp | sed 's/^/  /'
echo "aloft-sim: $(in_ns systemctl show aloft-sim -p Result --value)," \
     "$(tail -1 "$work/log/aloft-sim.log")"
status=$(in_ns cat "/proc/$daemon_pid/status")
expect() {  # what, extended regex the status must match
  grep -Eq "$2" <<<"$status" || { echo "try-units: aloftd's sandbox: $1" >&2; failed=1; }
}
expect "runs as root" '^Uid:[[:space:]]+[1-9]'
expect "has capabilities" '^CapEff:[[:space:]]+0+$'
expect "may gain privileges" '^NoNewPrivs:[[:space:]]+1$'
expect "no seccomp filter" '^Seccomp:[[:space:]]+2$'
[ "$(in_ns systemctl show aloftd -p MemoryMax --value)" != infinity ] ||
  { echo "try-units: aloftd has no memory cap" >&2; failed=1; }
grep -q '"finished": true' "$work/log/aloft-sim.log" ||
  { echo "try-units: the episode did not finish" >&2; failed=1; }
[ "$(in_ns systemctl show aloftd -p NRestarts --value)" = 0 ] ||
  { echo "try-units: aloftd was restarted" >&2; failed=1; }
in_ns systemctl stop aloftd
result="$(in_ns systemctl show aloftd -p Result --value)"
result+=" $(in_ns systemctl show aloftd -p ExecMainStatus --value)"
echo "aloftd stopped: $result"
[ "$result" = "success 0" ] || { echo "try-units: aloftd did not exit 0 on SIGTERM" >&2; failed=1; }
grep -E 'bus signed|realtime|SCHED_FIFO|stopped' "$work/log/aloftd.log" | sed 's/^/  aloftd: /'
if [ "$failed" -ne 0 ]; then
  for log in aloft-sim aloftd; do
    echo "--- $work/log/$log.log (its end):" >&2
    tail -n 15 "$work/log/$log.log" >&2
  done
fi
exit "$failed"
