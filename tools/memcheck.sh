#!/usr/bin/env bash
# Valgrind memcheck of a short life cycle of every FMU of target/fmu (FMI 2.0 through
# tests/c/fmi2_lifecycle.c: instantiate, initialise, step, get/set/serialize/deserialize the
# state, bad input, free, and load/unload cycles; FMI 3.0 and FMI 2.0 instantiate/free/unload
# cycles through tests/c/fmi_unload_leak.c). Fails on any leak (definite, indirect, possible),
# any invalid read or write and any use of an uninitialised value, except the explained
# entries of tools/valgrind.supp.
#
#   tools/memcheck.sh HARNESS UNLOAD_HARNESS FMU_DIR...
#
# Valgrind comes from the distribution (apt-get install valgrind, done here when run as root
# on a Debian-like system); where it cannot be had the check is SKIPPED with the reason and
# the script exits 0.
set -u
harness=$1 unload=$2
shift 2
t0=$SECONDS
if ! command -v valgrind >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "test-memcheck: installing valgrind (apt-get)"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind >/dev/null 2>&1 ||
      { apt-get update -qq >/dev/null 2>&1 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind >/dev/null 2>&1; }
  fi
  if ! command -v valgrind >/dev/null 2>&1; then
    echo "test-memcheck: SKIPPED: valgrind is not installed and cannot be installed here (apt-get install valgrind)"
    exit 0
  fi
fi
work=target/memcheck
mkdir -p "$work"
supp=$(dirname "$0")/valgrind.supp
vg=(valgrind -q --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect,possible
    --errors-for-leak-kinds=definite,indirect,possible --track-origins=yes --suppressions="$supp")
rc=0
for dir in "$@"; do
  md=$dir/modelDescription.xml
  grep -q 'fmiVersion="2' "$md" || continue
  id=$(sed -n 's/.*<CoSimulation modelIdentifier="\([^"]*\)".*/\1/p' "$md" | head -1)
  guid=$(sed -n 's/.*guid="\([^"]*\)".*/\1/p' "$md")
  token=$(sed -n 's/.*instantiationToken="\([^"]*\)".*/\1/p' "$dir-fmi3/modelDescription.xml" 2>/dev/null)
  # the FMU's own (stripped) binary, with the debug information it links to beside it, so that
  # reports carry function names and lines
  mkdir -p "$work/$id"
  cp "$dir/binaries/linux64/$id.so" "$work/$id/$id.so"
  [ -f target/fmu/bin/linux64/libhydrogenerator.so.debug ] && cp -u target/fmu/bin/linux64/libhydrogenerator.so.debug "$work/$id/"
  res="file://$(realpath "$dir")/resources"
  t=$SECONDS
  if "${vg[@]}" --log-file="$work/$id.lifecycle.log" "$harness" --cycles 2 --stop 0.2 "$work/$id/$id.so" "$md" "$res" default \
      >"$work/$id.lifecycle.out" 2>"$work/$id.lifecycle.err" &&
     "${vg[@]}" --log-file="$work/$id.unload.log" "$unload" "$work/$id/$id.so" "$guid" "$res" "${token:--}" 3 100000000 \
      >"$work/$id.unload.out" 2>&1; then
    echo "  $id: no leaks, no invalid accesses, no uninitialised values ($((SECONDS - t)) s under valgrind; $(grep -h 'lifecycle' "$work/$id.lifecycle.out"))"
  else
    echo "  $id: FAILED (see $work/$id.lifecycle.log, $work/$id.unload.log)"
    grep -h -m5 -E '^==[0-9]+== [A-Z0-9]' "$work/$id.lifecycle.log" "$work/$id.unload.log" | sed 's/^/    /'
    rc=1
  fi
done
echo "test-memcheck: $([ $rc = 0 ] && echo passed || echo FAILED) in $((SECONDS - t0)) s ($(valgrind --version))"
exit $rc
