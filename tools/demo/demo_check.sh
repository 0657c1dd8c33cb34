#!/usr/bin/env bash
# The ctests of the demo's progress line (tools/demo/CMakeLists.txt): its final line must agree
# with the final score aloft-sim prints as JSON.
#
#   demo_check.sh monitor MONITOR SIM SCENARIO URL WORK
#       aloft-monitor and aloft-sim (live, no daemon: the vehicle idles to the mission's end) at
#       --rate 100 on URL; the monitor must end by itself.
#   demo_check.sh demo ALOFT SCENARIO RATE WORK
#       `tools/aloft demo --scenario SCENARIO --rate RATE --record WORK/demo.lcmlog` (with
#       ALOFT_BUILD_DIR set by the test); it must exit 0.
#
# Either way the last progress line must say "episode over" and show the JSON's value and sim
# time, to the line's two and one decimals.
set -euo pipefail

fail() { printf 'demo_check: %s\n' "$*" >&2; exit 1; }

# within SHOWN EXACT HALF_UNIT: SHOWN is EXACT rounded to the unit (HALF_UNIT its half), give or
# take the rounding of a half (the JSON has ten digits, the line rounds the exact double).
within() {
  awk -v a="$1" -v b="$2" -v h="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= h * 1.001) }'
}

# check_final_line JSON_FILE PROGRESS_FILE
check_final_line() {
  local json line value time shown_value shown_time
  json="$(grep -E '^\{"value": ' "$1" | tail -n 1)" || fail "no JSON score line in $(cat "$1")"
  line="$(grep -E '^ t +[0-9.]+ s \| score ' "$2" | tail -n 1)" ||
    fail "no progress line in $(cat "$2")"
  value="$(sed -E 's/.*"value": ([-0-9.e+]+).*/\1/' <<<"$json")"
  time="$(sed -E 's/.*"sim_time_s": ([-0-9.e+]+).*/\1/' <<<"$json")"
  shown_value="$(sed -E 's/.*\| score +([-0-9.]+) \|.*/\1/' <<<"$line")"
  shown_time="$(sed -E 's/^ t +([0-9.]+) s .*/\1/' <<<"$line")"
  [[ $line == *"| episode over" ]] || fail "the last progress line does not say 'episode over': $line"
  within "$shown_value" "$value" 0.005 ||
    fail "the last progress line's score $shown_value is not the final score $value" \
         "(line: $line; JSON: $json)"
  within "$shown_time" "$time" 0.05 ||
    fail "the last progress line's time $shown_time s is not the final time $time s ($line)"
  printf 'final line agrees with the JSON: %s\n%s\n' "$line" "$json"
}

mode="${1:-}"
case "$mode" in
  monitor)
    [ $# -eq 6 ] || fail "usage: demo_check.sh monitor MONITOR SIM SCENARIO URL WORK"
    monitor="$2" sim="$3" scenario="$4" url="$5" work="$6"
    mkdir -p "$work"
    "$monitor" --lcm-url "$url" 2>"$work/monitor.err" &
    monitor_pid=$!
    sleep 0.5  # the monitor listening before the sim's first message
    "$sim" --scenario "$scenario" --rate 100 --lcm-url "$url" >"$work/sim.out" 2>"$work/sim.err" ||
      fail "aloft-sim failed: $(cat "$work/sim.err")"
    # The monitor ends by itself: at the latest 2 s after the episode's end.
    for _ in $(seq 50); do kill -0 "$monitor_pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$monitor_pid" 2>/dev/null; then
      kill "$monitor_pid"
      fail "aloft-monitor did not end by itself 5 s after the episode: $(cat "$work/monitor.err")"
    fi
    wait "$monitor_pid" || fail "aloft-monitor exited with $?: $(cat "$work/monitor.err")"
    check_final_line "$work/sim.out" "$work/monitor.err"
    ;;
  demo)
    [ $# -eq 5 ] || fail "usage: demo_check.sh demo ALOFT SCENARIO RATE WORK"
    aloft="$2" scenario="$3" rate="$4" work="$5"
    mkdir -p "$work"
    status=0
    "$aloft" demo --scenario "$scenario" --rate "$rate" --record "$work/demo.lcmlog" \
      >"$work/demo.out" 2>"$work/demo.err" || status=$?
    [ "$status" -eq 0 ] || fail "tools/aloft demo exited with $status: $(cat "$work/demo.err")"
    check_final_line "$work/demo.out" "$work/demo.err"
    ;;
  *) fail "unknown mode '$mode' (monitor or demo)" ;;
esac
