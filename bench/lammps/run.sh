#!/usr/bin/env bash
# LAMMPS reference for the spall benchmark block (needs `apt-get install -y lammps`, and python3).
#   bench/lammps/run.sh [SITES=23] [STRETCH=0] [STEPS=20]
# STRETCH is the isotropic stretch u_face / delta of BM_Rk4StepBreak (0.65 breaks ~45 % of the
# bonds within 20 steps; fix bond/break breaks at most one bond per atom per step). Prints the
# loop time per step and LAMMPS's timing breakdown. Work files go to $TMPDIR (default /tmp).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
sites=${1:-23} stretch=${2:-0} steps=${3:-20}
work=$(mktemp -d "${TMPDIR:-/tmp}/spall_lammps.XXXXXX")
trap 'rm -rf "$work"' EXIT
python3 "$here/make_block.py" "$sites" "$stretch" "$work/block"
lmp -var prefix "$work/block" -var nsteps "$steps" -in "$here/in.block" -log "$work/log" -screen none
grep -A2 '^Step' "$work/log"
grep -E '^(Pair|Bond|Neigh|Modify) ' "$work/log"
awk '/^Loop time of/ {printf "LAMMPS %s^3 stretch %s: %.3f ms/step (%d steps, %s atoms)\n", s, st, 1000 * $4 / $9, $9, $12}' \
  s="$sites" st="$stretch" "$work/log"
