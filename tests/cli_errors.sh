#!/usr/bin/env bash
# Bad input to a scene executable: exactly one error line on stderr, exit code 1, and earlier
# results in the output directory left untouched. Usage: cli_errors.sh <spall-run> <work dir>
set -u
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work/out" && cd "$work" || exit 1
echo "earlier" > out/summary.json
cat > good.ini <<INI
[run]
output = $work/out
steps = 10
[lattice]
size = 464e-9 464e-9 464e-9
radius = 58e-9
[engines]
list = collider bond_force hertz_law rk4
INI
fail=0
check() { # name, expected text, args...
  local name=$1 text=$2; shift 2
  "$exe" "$@" --no-progress >/dev/null 2>err.txt; local rc=$?
  local lines; lines=$(wc -l < err.txt)
  if [ "$rc" -ne 1 ] || [ "$lines" -ne 1 ] || ! grep -q -- "$text" err.txt; then
    echo "FAIL $name: rc=$rc lines=$lines: $(cat err.txt)"; fail=1
  else
    echo "ok   $name: $(cat err.txt)"
  fi
  if [ "$(cat out/summary.json)" != "earlier" ]; then echo "FAIL $name: earlier results changed"; fail=1; fi
}
check "unknown key" "unknown key 'rk4.dtt'" good.ini --set rk4.dtt=1e-13
check "wrong type" "not a number" good.ini --set collider.skin=wide
check "out of range" "out of range" good.ini --set lattice.porosity=1.2
check "negative radius" "out of range" good.ini --set lattice.radius=-5e-8
check "missing file" "cannot read scene file" does_not_exist.ini
check "dt above limit" "above the critical time step estimate" good.ini --set rk4.dt=1e-9
check "bad option" "unrecognised option" good.ini --frobnicate
check "unknown engine" "unknown engine" good.ini --set "engines.list=collider warp rk4"
exit $fail
