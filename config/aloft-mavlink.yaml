# aloft-mavlink: the vehicle bridge between aloftd's LCM bus and a MAVLink autopilot (PX4 in
# offboard mode, ArduPilot in GUIDED). Every key is here with its default; every key is optional
# (a missing one keeps its default), and `aloft-mavlink --set KEY=VALUE` overrides one after
# --config (a full key or its unambiguous tail: altitude_m, mavlink.link). Times are bridge
# seconds: the bridge's steady clock times --time-scale (1 on a real vehicle). Each number's
# range is checked; a value out of it, not finite, of the wrong type or an unknown key is refused
# as FILE:LINE: key: reason, and the bridge exits 2.

mavlink:            # the link to the autopilot and the ids on it
  link: "udp:0.0.0.0:14540"  # where the autopilot is: udp:BIND_HOST:PORT (listen; reply to whoever sent the last valid frame: PX4 SITL's offboard port is 14540), udpout:HOST:PORT (send there), serial:DEVICE[:BAUD] (a tty, 57600 baud by default); --link overrides it
  system_id: 1      # the bridge's own system id: a companion computer shares its vehicle's; integer 1-255
  component_id: 191 # the bridge's own component id: 191 is MAV_COMP_ID_ONBOARD_COMPUTER; integer 1-255
  target_system: 1  # the autopilot's system id: heartbeats, telemetry and acks are taken from it alone, commands go to it; integer 1-255
  target_component: 1  # the autopilot's component id (1: MAV_COMP_ID_AUTOPILOT1); 0 takes any component; integer 0-255
  heartbeat_rate_hz: 1.0  # the bridge's own HEARTBEAT (type onboard controller, autopilot invalid): MAVLink's 1 Hz; Hz, 0.1 to 100

vehicle:            # what the bridge asks of the vehicle, and when it gives it back
  autopilot: px4    # which mode numbers: px4 (OFFBOARD 6, HOLD 4/3) | ardupilot (ArduCopter: GUIDED 4, LOITER 5)
  setpoint_rate_hz: 20.0  # SET_POSITION_TARGET_LOCAL_NED stream; PX4 leaves OFFBOARD below 2 Hz, and aloftd's executor commands at 20 Hz; Hz, 2 to 100
  altitude_m: 20.0  # the height flown, above the home (frame.origin home) or the local origin (local): aloft plans in 2D; m, > 0 and <= 10000
  acceptance_radius_m: 1.0  # a waypoint is reached within this distance and the next becomes the setpoint (aloftd's own arrival tolerance is 1 m); m, > 0 and <= 1e5
  request_offboard: false  # true: ask for OFFBOARD (GUIDED) once, after stream_before_offboard_s of streaming while aloftd's commands come; false: the pilot switches (or SIGUSR1 asks)
  arm: false        # true: arm before asking for OFFBOARD; false: the pilot arms (a bridge that arms a vehicle is a choice to make on purpose)
  stream_before_offboard_s: 1.0  # setpoints stream this long before OFFBOARD is asked for: PX4 refuses OFFBOARD without a stream; s, 0 to 60
  command_timeout_s: 0.5  # no ALOFT_COMMAND for this long: hold where the vehicle is, as aloft-sim and PX4 do (aloftd hovers after 0.5 s without a vehicle state); s, > 0 and <= 3600
  handback_after_s: 10.0  # no ALOFT_COMMAND for this long (since the last, or since the stream began): ask for HOLD (LOITER) and stop streaming; s, > 0 and <= 3600, and >= command_timeout_s
  telemetry_timeout_s: 1.0  # no LOCAL_POSITION_NED for this long: the setpoints would be blind, so ask for HOLD (LOITER) and stop streaming; s, > 0 and <= 3600
  handback_on_exit: true  # on SIGTERM or SIGINT, ask for HOLD (LOITER) if the vehicle is in OFFBOARD (GUIDED), then exit; false: just stop streaming (PX4's own offboard-loss failsafe then acts)

frame:              # aloft's world frame to the autopilot's local NED frame (docs/frames.md)
  origin: home      # home: HOME_POSITION's local (x, y) is the mission's vehicle start (the vehicle takes off where the mission starts) | local: local_origin_* below are the aloft coordinates of the local NED origin
  local_origin_x_m: 0.0  # origin local: aloft x of NED (0, 0); m, -1e6 to 1e6
  local_origin_y_m: 0.0  # origin local: aloft y of NED (0, 0); m, -1e6 to 1e6
  x_axis_bearing_deg: 90.0  # the bearing of aloft's +x, clockwise from north: 90 puts +x east and +y north (what aloft-sim's MAVLink face assumes); deg, -360 to 360
