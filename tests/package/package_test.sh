#!/usr/bin/env bash
# The installed package's tests (ctest label `package`; docs/install.md):
#   install   BUILD WORK        `cmake --install BUILD --prefix WORK/prefix`, then the tree: the
#                               library, headers, CMake and pkg-config files, LCM types, config
#                               and units whose paths are under the prefix
#   cmake     BUILD WORK CXX    configure and build tests/package/consumer (copied out of the
#                               tree) with find_package(aloft) against WORK/prefix, and run it
#   pkgconfig BUILD WORK CXX    compile the consumer's main.cpp with CXX and
#                               `pkg-config --cflags --libs aloft lcm`, and run it
#   deb       BUILD WORK        `cpack -G DEB`, `dpkg -x` into WORK/root (never dpkg -i), its paths,
#                               conffiles, and `systemd-analyze verify --root` on its units
# Exits 77 (ctest's skip) only where a tool is missing, naming it.
set -euo pipefail

mode="$1" build="$2" work="$3" cxx="${4:-c++}"
here="$(cd "$(dirname "$0")" && pwd)"
prefix="$work/prefix"
failed=0
fail() { echo "package_test $mode: $*" >&2; failed=1; }
skip() { echo "package_test $mode: skipped: $*" >&2; exit 77; }
need() { command -v "$1" >/dev/null || skip "no $1 ($2)"; }
# The consumer's line for the shipped default scenario (3 agents, the first building 30 x 25 m,
# (55, 50) inside it, (10, 10) the start in the open).
expected='mission default: 3 agents, obstacle 0 area 750.0 m^2, (55, 50) free: no,'
expected+=' (10, 10) free: yes'
check_consumer() {  # program
  local out
  out="$("$1" "$prefix/share/aloft/scenarios/default.yaml")" || { fail "$1 failed"; return; }
  echo "consumer: $out"
  [ "$out" = "$expected" ] || fail "the consumer printed '$out', not '$expected'"
}
has() { [ -e "$1" ] || fail "missing: ${1#"$work"/}"; }

# libaloft is one static library per part (lib/layers.txt), each installed.
parts="$(sed -n 's/^\([a-z_]*\):.*/\1/p' "$(dirname "$0")/../../lib/layers.txt")"
[ -n "$parts" ] || fail "lib/layers.txt lists no parts"

case "$mode" in
install)
  rm -rf "$work" && mkdir -p "$work"
  cmake --install "$build" --prefix "$prefix" >"$work/install.log" ||
    { cat "$work/install.log" >&2; exit 1; }
  libdir="$(dirname "$(find "$prefix" -name aloftConfig.cmake -printf '%h')")"
  libdir="${libdir%/cmake}"
  for part in $parts; do has "$libdir/libaloft_$part.a"; done
  for f in "$libdir/cmake/aloft/aloftConfigVersion.cmake" \
           "$libdir/cmake/aloft/aloftTargets.cmake" "$libdir/cmake/aloft/aloftLcmtypesTargets.cmake" \
           "$libdir/pkgconfig/aloft.pc" \
           "$prefix/include/aloft/geometry/polygon.hpp" "$prefix/include/aloft/world/scenario_loader.hpp" \
           "$prefix/include/aloft/mission_t.hpp" "$prefix/include/aloft/vehicle_state_t.hpp" \
           "$prefix/share/aloft/lcmtypes/mission_t.lcm" "$prefix/share/aloft/java/aloft-lcmtypes.jar" \
           "$prefix/share/aloft/scenarios/default.yaml" "$prefix/etc/aloft/aloftd.yaml" \
           "$prefix/etc/aloft/aloft-mavlink.yaml" "$prefix/share/aloft/config/aloft-mavlink.yaml" \
           "$prefix/bin/aloftd" "$prefix/bin/aloft-sim" "$prefix/bin/aloft-mavlink"; do
    has "$f"
  done
  lcm_sources=$(find "$here/../../lcmtypes" -name '*.lcm' | wc -l)
  lcm_installed=$(find "$prefix/share/aloft/lcmtypes" -name '*.lcm' | wc -l)
  headers=$(find "$prefix/include/aloft" -maxdepth 1 -name '*_t.hpp' | wc -l)
  if [ "$lcm_installed" != "$lcm_sources" ] || [ "$headers" != "$lcm_sources" ]; then
    fail "$lcm_sources .lcm files, but $lcm_installed installed and $headers generated headers"
  fi
  # Nothing installed may point back into the sources or the build (the prefix aside, which
  # here lies inside the build), nor name the private aloft_options.
  src="$(cd "$here/../.." && pwd)"
  for f in "$libdir"/cmake/aloft/*.cmake "$libdir/pkgconfig/aloft.pc"; do
    if sed "s|$prefix||g" "$f" | grep -q -e "$src" -e "$build" -e aloft_options; then
      fail "${f#"$prefix"/} names the sources, the build or aloft_options"
    fi
  done
  for unit in aloftd aloft-sim aloft-mavlink; do
    file="$prefix/lib/systemd/system/$unit.service"
    has "$file"
    [ -e "$file" ] || continue
    grep -q "^ExecStart=$prefix/bin/$unit " "$file" || fail "$unit.service: $(grep ExecStart= "$file")"
    grep -q "^LoadCredential=bus-key:$prefix/etc/aloft/bus.key$" "$file" ||
      fail "$unit.service: $(grep LoadCredential= "$file")"
  done
  grep -q -- "--config $prefix/etc/aloft/aloftd.yaml" "$prefix/lib/systemd/system/aloftd.service" ||
    fail "aloftd.service does not read $prefix/etc/aloft/aloftd.yaml"
  grep -q -- "--config $prefix/etc/aloft/aloft-mavlink.yaml" \
    "$prefix/lib/systemd/system/aloft-mavlink.service" ||
    fail "aloft-mavlink.service does not read $prefix/etc/aloft/aloft-mavlink.yaml"
  grep -q -- "--scenario $prefix/share/aloft/scenarios/default.yaml" \
    "$prefix/lib/systemd/system/aloft-sim.service" || fail "aloft-sim.service's scenario"
  grep -q "^prefix=$prefix$" "$libdir/pkgconfig/aloft.pc" ||
    fail "aloft.pc: $(grep prefix= "$libdir/pkgconfig/aloft.pc")"
  echo "installed into $prefix: $(find "$prefix" -type f | wc -l) files"
  ;;
cmake)
  need cmake "Debian: cmake"
  rm -rf "$work/consumer" && mkdir -p "$work/consumer"
  cp "$here/consumer/CMakeLists.txt" "$here/consumer/main.cpp" "$work/consumer/"
  cmake -S "$work/consumer" -B "$work/consumer/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_STANDARD=20 -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/consumer/configure.log" 2>&1 ||
    { cat "$work/consumer/configure.log" >&2; exit 1; }
  cmake --build "$work/consumer/build" >"$work/consumer/build.log" 2>&1 ||
    { cat "$work/consumer/build.log" >&2; exit 1; }
  # It is the installed package that was found, not the build tree's.
  grep -q "aloft_DIR:PATH=$prefix/" "$work/consumer/build/CMakeCache.txt" ||
    fail "find_package(aloft) found $(grep aloft_DIR "$work/consumer/build/CMakeCache.txt")"
  check_consumer "$work/consumer/build/aloft-consumer"
  ;;
pkgconfig)
  need pkg-config "Debian: pkg-config"
  pc_dir="$(dirname "$(find "$prefix" -name aloft.pc)")"
  flags="$(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags --libs aloft lcm)" ||
    { fail "pkg-config --cflags --libs aloft lcm failed"; exit 1; }
  echo "pkg-config --cflags --libs aloft lcm: $flags"
  mkdir -p "$work/pkgconfig"
  # shellcheck disable=SC2086 # the flags are words
  "$cxx" -std=c++20 -O1 "$here/consumer/main.cpp" -o "$work/pkgconfig/aloft-consumer" $flags ||
    { fail "compiling main.cpp with pkg-config's flags failed"; exit 1; }
  check_consumer "$work/pkgconfig/aloft-consumer"
  ;;
deb)
  need cpack "Debian: cmake"
  need dpkg-deb "Debian: dpkg"
  need dpkg-shlibdeps "Debian: dpkg-dev"
  need systemd-analyze "Debian: systemd"
  [ -d /lib/systemd/system ] || skip "no /lib/systemd/system (Debian: systemd)"
  rm -rf "$work" && mkdir -p "$work"
  version="$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")"
  (cd "$build" && cpack -G DEB -B "$work/cpack") >"$work/cpack.log" 2>&1 ||
    { cat "$work/cpack.log" >&2; exit 1; }
  deb="$work/cpack/aloft_${version}_$(dpkg --print-architecture).deb"
  [ -f "$deb" ] || { fail "no $deb: $(ls "$work/cpack")"; exit 1; }
  echo "built $(basename "$deb") ($(du -h "$deb" | cut -f1))"
  root="$work/root" control="$work/control"
  dpkg-deb -x "$deb" "$root"
  dpkg-deb -e "$deb" "$control"
  unitdir=""
  for d in "$root/lib/systemd/system" "$root/usr/lib/systemd/system"; do
    [ -f "$d/aloftd.service" ] && unitdir="$d"
  done
  [ -n "$unitdir" ] || fail "no aloftd.service under lib/systemd/system or usr/lib/systemd/system"
  for f in "$root/etc/aloft/aloftd.yaml" "$root/usr/bin/aloftd" "$root/usr/bin/aloft-sim" \
           "$root/etc/aloft/aloft-mavlink.yaml" "$root/usr/bin/aloft-mavlink" \
           "$root/usr/include/aloft/geometry/polygon.hpp" "$root/usr/include/aloft/mission_t.hpp" \
           "$root/usr/share/aloft/lcmtypes/mission_t.lcm" "$root/usr/share/aloft/scenarios/default.yaml"; do
    has "$f"
  done
  for what in aloftConfig.cmake aloft.pc $(for part in $parts; do echo "libaloft_$part.a"; done); do
    [ -n "$(find "$root/usr/lib" -name "$what")" ] || fail "no $what under /usr/lib"
  done
  [ "$(cat "$control/conffiles" 2>/dev/null)" = "$(printf '%s\n' /etc/aloft/aloftd.yaml /etc/aloft/aloft-mavlink.yaml)" ] ||
    fail "conffiles: '$(cat "$control/conffiles" 2>/dev/null)', not /etc/aloft/aloftd.yaml and /etc/aloft/aloft-mavlink.yaml"
  depends="$(sed -n 's/^Depends: //p' "$control/control")"
  echo "Depends: $depends"
  for lib in libc6 liblcm; do
    grep -q "$lib" <<<"$depends" || fail "Depends names no $lib"
  done
  for field in Maintainer Section Description; do
    grep -q "^$field: ." "$control/control" || fail "control has no $field"
  done
  if [ -n "$unitdir" ]; then
    for unit in aloftd aloft-sim aloft-mavlink; do
      grep -q "^ExecStart=/usr/bin/$unit " "$unitdir/$unit.service" ||
        fail "$unit.service: $(grep ExecStart= "$unitdir/$unit.service")"
      grep -q '^LoadCredential=bus-key:/etc/aloft/bus.key$' "$unitdir/$unit.service" ||
        fail "$unit.service: $(grep LoadCredential= "$unitdir/$unit.service")"
    done
    # The units as installed, in the scratch root: verify resolves ExecStart= (/usr/bin/aloftd)
    # inside --root, so the programs must be where the units say. The root also gets this
    # machine's own systemd units (sysinit.target, network-online.target, ...), as any machine
    # the package goes on has them.
    mkdir -p "$root/lib/systemd/system"
    cp -a /lib/systemd/system/. "$root/lib/systemd/system/"
    if ! systemd-analyze verify --root="$root" "${unitdir#"$root"}/aloftd.service" \
        "${unitdir#"$root"}/aloft-sim.service" "${unitdir#"$root"}/aloft-mavlink.service" \
        >"$work/verify.log" 2>&1; then
      fail "systemd-analyze verify --root: $(cat "$work/verify.log")"
    fi
    # verify also passes with nothing to say; what it said goes into the log.
    sed 's/^/verify: /' "$work/verify.log"
  fi
  ;;
*)
  echo "usage: package_test.sh install|cmake|pkgconfig|deb BUILD WORK [CXX]" >&2
  exit 2
  ;;
esac
exit "$failed"
