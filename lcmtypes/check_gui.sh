#!/usr/bin/env bash
# Tests of LCM's two windows as the operator starts them, each on a private Xvfb and private LCM
# URLs, with the very commands tools/aloft runs (--no-build: ctest never rebuilds or installs).
#
#   check_gui.sh spy ALOFT BUILD_DIR SIM SCENARIO PORT TYPE_COUNT PROBE_JAR CHANNEL=TYPE...
# (ctest lcm_spy_live) `tools/aloft spy --lcm-url URL` while aloft-sim flies SCENARIO on URL:
#   (a) lcm-spy is still running after MIN_UP seconds (a JVM that cannot start, as with Debian's
#       wrapper's -Xincgc under Java 17, or a missing chart jar, ends at once), it found
#       TYPE_COUNT LCM types, and nothing threw on its threads;
#   (b) its channel table shows each CHANNEL decoded as its TYPE (not "?? <fingerprint>") with
#       messages received, and no ALOFT_ channel undecoded (LCM_SELF_TEST, the packet LCM sends
#       itself as it starts to listen, is no LCM type: lcm-spy may show it as "??"). The table
#       is read inside the real program by a Java agent (SpyProbe.java in PROBE_JAR, given
#       through JAVA_TOOL_OPTIONS, which every java honours) that writes its rows to a file
#       twice a second.
#
#   check_gui.sh replay ALOFT BUILD_DIR SIM SCENARIO PORT
# (ctest lcm_replay_live) records a few seconds of aloft-sim with lcm-logger on one URL, then
# `tools/aloft replay LOG --lcm-url URL2`: the player stays up MIN_UP seconds, and what
# lcm-logger records from URL2 holds every channel of LOG, at least half its size.
#
# The URLs' ports are PORT + 2 * (PID % 50) and the next, so two runs at once (as on a shared
# machine) do not hear each other.
# ALOFT is tools/aloft, BUILD_DIR the build folder (its aloft-lcmtypes.jar), SIM aloft-sim.
# Xvfb missing is a failure, not a skip: tools/aloft setup installs it (package xvfb).
set -euo pipefail

usage() {
  echo "usage: check_gui.sh spy ALOFT BUILD_DIR SIM SCENARIO PORT TYPE_COUNT PROBE_JAR" \
       "CHANNEL=TYPE..." >&2
  echo "       check_gui.sh replay ALOFT BUILD_DIR SIM SCENARIO PORT" >&2
  exit 2
}
[ $# -ge 6 ] || usage
mode="$1" aloft="$2" build_dir="$3" sim="$4" scenario="$5" port="$6"
shift 6

MIN_UP=10       # seconds the window must stay up (bash's SECONDS: at least 9)
DEADLINE=90     # seconds to wait for what it must show (a loaded 2-core machine)

fail() { echo "check_gui: FAIL: $*" >&2; exit 1; }

command -v Xvfb >/dev/null || fail "Xvfb not found: install xvfb (tools/aloft setup does)"
for file in "$aloft" "$sim" "$scenario"; do
  [ -e "$file" ] || fail "$file does not exist"
done

work="$(mktemp -d "${TMPDIR:-/tmp}/aloft-gui-check.XXXXXX")"
pids=()
stop() {  # stop PID...: TERM each, then wait for it
  local pid
  for pid in "$@"; do kill "$pid" 2>/dev/null || true; done
  for pid in "$@"; do wait "$pid" 2>/dev/null || true; done
}
cleanup() {
  [ ${#pids[@]} -eq 0 ] || stop "${pids[@]}"
  rm -rf "$work"
}
trap cleanup EXIT

# A private X server. -displayfd makes Xvfb pick a free display itself and say which once it is
# ready, so parallel runs cannot race for one (as xvfb-run -a's guess can).
exec 3> "$work/display"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset > "$work/xvfb.log" 2>&1 &
xvfb=$!
pids+=($xvfb)
exec 3>&-
for _ in $(seq 100); do
  [ -s "$work/display" ] && break
  kill -0 "$xvfb" 2>/dev/null || fail "Xvfb did not start: $(cat "$work/xvfb.log")"
  sleep 0.1
done
[ -s "$work/display" ] || fail "Xvfb gave no display within 10 s: $(cat "$work/xvfb.log")"
display=":$(tr -d '[:space:]' < "$work/display")"
echo "check_gui: Xvfb on $display"

port=$((port + 2 * ($$ % 50)))
url="udpm://239.255.76.67:$port?ttl=0"

# check_up PID NAME LOG: fails, showing LOG, unless PID still runs.
check_up() {
  local status=0
  kill -0 "$1" 2>/dev/null && return 0
  wait "$1" || status=$?
  echo "--- $2's output:"; cat "$3"
  fail "$2 exited (status $status) after $((SECONDS - started)) s"
}

check_spy() {
  [ $# -ge 3 ] || usage
  local type_count="$1" probe_jar="$2" spy
  shift 2
  local expected=("$@")
  [ -e "$probe_jar" ] || fail "$probe_jar does not exist"
  local table="$work/table.tsv"
  DISPLAY="$display" ALOFT_BUILD_DIR="$build_dir" \
    JAVA_TOOL_OPTIONS="-javaagent:$probe_jar=$table" \
    "$aloft" spy --no-build --lcm-url "$url" > "$work/spy.log" 2>&1 &
  spy=$!
  pids+=($spy)
  started=$SECONDS
  # Real aloft messages on the same URL: the live simulator with no daemon (its vehicle idles,
  # and it still publishes its mission, vehicle state, detections and score).
  "$sim" --scenario "$scenario" --rate 1 --lcm-url "$url" > "$work/sim.log" 2>&1 &
  pids+=($!)

  # decoded_all: lcm-spy's window is up, every expected CHANNEL=TYPE is a row with that type and
  # messages, and no ALOFT_ row is undecoded.
  decoded_all() {
    local pair channel type
    [ -s "$table" ] || return 1
    awk -F'\t' '$1 == "windows" && $2 + 0 > 0 { ok = 1 } END { exit !ok }' "$table" || return 1
    if awk -F'\t' '$1 == "channel" && $2 ~ /^ALOFT_/ && $3 ~ /^\?\?/ { bad = 1 }
                    END { exit !bad }' "$table"; then
      return 1
    fi
    for pair in "${expected[@]}"; do
      channel="${pair%%=*}" type="${pair#*=}"
      awk -F'\t' -v c="$channel" -v t="$type" \
        '$1 == "channel" && $2 == c && $3 == t && $4 + 0 > 0 { ok = 1 } END { exit !ok }' \
        "$table" || return 1
    done
  }
  show() {
    echo "--- lcm-spy's output:"; cat "$work/spy.log"
    echo "--- lcm-spy's channel table:"; cat "$table" 2>/dev/null || echo "(none read)"
    echo "--- aloft-sim's output:"; tail -n 5 "$work/sim.log"
  }

  while :; do
    check_up "$spy" lcm-spy "$work/spy.log"
    if [ $((SECONDS - started)) -ge "$MIN_UP" ] && decoded_all; then break; fi
    if [ $((SECONDS - started)) -ge "$DEADLINE" ]; then
      show
      fail "in $DEADLINE s lcm-spy did not show every channel decoded (${expected[*]})"
    fi
    sleep 0.5
  done
  show
  grep -qx "Found $type_count LCM types" "$work/spy.log" ||
    fail "lcm-spy did not say 'Found $type_count LCM types' (the aloft types jar)"
  # An exception on Swing's thread leaves the window up but broken.
  if grep -q "^Exception in thread" "$work/spy.log"; then fail "lcm-spy threw (see above)"; fi
  echo "check_gui: lcm-spy up $((SECONDS - started)) s on $url, every channel decoded:" \
       "${expected[*]}"
}

# channels LOG: the channel names in an LCM log, one a line, sorted (they are plain text there).
channels() { grep -a -o 'ALOFT_[A-Z_]*' "$1" | sort -u; }

check_replay() {
  [ $# -eq 0 ] || usage
  local log="$work/flight.lcmlog" replayed="$work/replayed.lcmlog"
  local url2="udpm://239.255.76.67:$((port + 1))?ttl=0" logger flying player size
  # A few seconds of a flight, recorded.
  lcm-logger --lcm-url="$url" --quiet --force "$log" > "$work/logger.log" 2>&1 &
  logger=$!
  pids+=($logger)
  sleep 1
  "$sim" --scenario "$scenario" --rate 5 --lcm-url "$url" > "$work/sim.log" 2>&1 &
  flying=$!
  pids+=($flying)
  sleep 4
  stop "$flying" "$logger"
  [ -s "$log" ] || fail "lcm-logger recorded nothing from aloft-sim ($(cat "$work/logger.log"))"
  echo "check_gui: recorded $(stat -c %s "$log") bytes on channels" $(channels "$log")

  lcm-logger --lcm-url="$url2" --quiet --force "$replayed" > "$work/logger2.log" 2>&1 &
  pids+=($!)
  sleep 1
  DISPLAY="$display" ALOFT_BUILD_DIR="$build_dir" \
    "$aloft" replay "$log" --no-build --lcm-url "$url2" > "$work/player.log" 2>&1 &
  player=$!
  pids+=($player)
  started=$SECONDS
  while :; do
    check_up "$player" "the log player" "$work/player.log"
    size=$(stat -c %s "$replayed" 2>/dev/null || echo 0)
    if [ $((SECONDS - started)) -ge "$MIN_UP" ] && [ $((2 * size)) -ge "$(stat -c %s "$log")" ] &&
       [ "$(channels "$replayed")" = "$(channels "$log")" ]; then
      break
    fi
    if [ $((SECONDS - started)) -ge "$DEADLINE" ]; then
      echo "--- the log player's output:"; cat "$work/player.log"
      fail "in $DEADLINE s the replay onto $url2 brought $size bytes on channels" \
           $(channels "$replayed") "(recorded: $(stat -c %s "$log") bytes on" $(channels "$log")")"
    fi
    sleep 0.5
  done
  echo "--- the log player's output:"; cat "$work/player.log"
  if grep -q "^Exception in thread" "$work/player.log"; then fail "the log player threw"; fi
  echo "check_gui: the log player up $((SECONDS - started)) s, replayed $size bytes onto $url2"
}

case "$mode" in
  spy) check_spy "$@" ;;
  replay) check_replay "$@" ;;
  *) usage ;;
esac
