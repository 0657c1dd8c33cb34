#!/usr/bin/env bash
# aloft-sim ($ALOFT_SIGNED_SIM) with its arguments and a fresh bus key ($ALOFT_SIGNED_SIM_KEY,
# rewritten each run): a signed bus for lcm_spy_live_signed (bus/CMakeLists.txt).
set -euo pipefail
: "${ALOFT_SIGNED_SIM:?the aloft-sim to run}" "${ALOFT_SIGNED_SIM_KEY:?where to put the key}"
umask 077
rm -f "$ALOFT_SIGNED_SIM_KEY"
head -c 32 /dev/urandom > "$ALOFT_SIGNED_SIM_KEY"
exec "$ALOFT_SIGNED_SIM" --bus-key "$ALOFT_SIGNED_SIM_KEY" "$@"
