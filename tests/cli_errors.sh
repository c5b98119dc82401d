#!/usr/bin/env bash
# Hostile input to every executable, one table row per input. Each must give exit code 1 (no
# signal, no hang), exactly one stderr line containing the expected key, file or value, create
# no file or directory, and leave a finished run byte-identical. Scene executables run each row
# twice: into a run directory that does not exist yet (it must not appear) and into the finished
# run (it must not change).
# Usage: cli_errors.sh <spall-run> <spall-impact> <spall-nanoindent> <spall-analyze> <work dir>
set -u
run=$1 impact=$2 nano=$3 analyze=$4 work=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
cat > good.ini <<INI
[run]
output = $work/out
steps = 10
[lattice]
size = 464e-9 464e-9 464e-9
radius = 58e-9
[engines]
list = collider bond_force hertz_law rk4 energy_tracker
INI
"$run" good.ini --no-progress >/dev/null 2>&1 || { echo "FAIL: the good scene does not run"; exit 1; }
[ -f out/summary.json ] || { echo "FAIL: no finished run"; exit 1; }
# A finished nanoindentation run for spall-analyze (and a left-over ph.csv next to it).
"$nano" --preset smoke --no-progress --set run.output="$work/nano" --set indenter_load.p_max=2e-4 \
  >/dev/null 2>&1 || { echo "FAIL: the smoke nanoindentation does not run"; exit 1; }
mkdir -p incomplete leftover && cp nano/ph.csv incomplete/ph.csv && cp nano/ph.csv leftover/old.csv
cp nano/summary.json leftover/summary.json
printf 'time,load\n0,0\n' > nodepth.csv
printf 'time,load,depth\n0,0,0\n1e-9,nan,1e-9\n2e-9,0,0\n3e-9,0,0\n' > nan_ph.csv
printf '\033[2Jt,l,d%0200d\n0,0,0\n' 0 > control_ph.csv # a header with a terminal escape

csv() { printf 'x,y,z,vx,vy,vz,radius,material,fixed\n%b' "$1" > "$2"; }
csv '0,0,0,0,0,0,1e-7,0,0\n0,0,0,0,0,0,1e-7,0,0\n' coincident.csv
csv '0,0,0,0,0,0,1e-7,0,0\n1e-12,0,0,0,0,0,1e-7,0,0\n' near.csv
printf 'x,y,z,vx,vy,vz,material,fixed\n0,0,0,0,0,0,0,0\n' > nocol.csv
printf 'x,y,z,vx,vy,vz,radius,material,fixed,radius\n0,0,0,0,0,0,1e-7,0,0,2e-7\n' > twocol.csv
csv '0,0,0,0,0,0,1e-7,0,0\n2e-7,0,0,0,0,0,1e-7,0,0,1\n' extra.csv
csv 'abc,0,0,0,0,0,1e-7,0,0\n' text.csv
csv '0,nan,0,0,0,0,1e-7,0,0\n' nan.csv
csv '0,0,0,0,0,0,-1e-7,0,0\n' negative.csv
csv '0,0,0,0,0,0,1e-7,7,0\n' material.csv
csv '0,0,0,0,0,0,1e-7,0,0.5\n' fixed_half.csv
csv '0,0,0,0,0,0,1e-7,1e300,0\n' material_huge.csv
csv '0,0,0,0,0,0,1e300,0,0\n' radius_huge.csv
csv '0,0,0,0,0,0,1e-300,0,0\n' radius_tiny.csv
: > empty.csv
particles() { # scene with a particles CSV
  printf '[run]\nsteps = 2\n[particles_csv]\nfile = %s\n[engines]\nlist = collider hertz_law rk4\n' "$1"
}
printf 'x,y,z,vx,vy,vz,radius,material,fixed,group\n0,0,0,0,0,0,1e-7,0,0,grain\n' > group.csv
particles "$work/out" > p_dir.ini
for f in coincident near nocol twocol extra text nan negative material fixed_half material_huge radius_huge radius_tiny empty missing group; do
  particles "$work/$f.csv" > "p_$f.ini"
done
body='[lattice]\nsize = 464e-9 464e-9 464e-9\nradius = 58e-9\n[engines]\nlist = rk4\n'
printf "[run]\nsteps = 1\n[latice]\nradius = 58e-9\n$body" > misspelt.ini
printf "[run]\nsteps = 1\n$body[lattice]\nporosity = 0.1\n" > dup_section.ini
printf '[run]\nsteps = 1\n[lattice]\nsize = 464e-9 464e-9 464e-9\nradius = 58e-9\nradius = 50e-9\n[engines]\nlist = rk4\n' > dup_key.ini
printf '[lattice\nradius = 1\n' > header.ini
printf 'radius = 1\n' > outside.ini
printf '[lattice]\nradius\n' > noeq.ini
printf "[material.x]\nE = 1e9\n$body" > material_name.ini
printf '[run]\nsteps = 1\n[engines]\nlist = rk4\n' > nobodies.ini
printf '[sphere.a]\nradius = 1e-7\n[engines]\nlist =\n' > noengines.ini

snapshot() { (cd "$work" && find . -path ./err.txt -prune -o -print | sort && find out nano -type f -print0 | sort -z | xargs -0 sha256sum); }
fail=0 n=0
try() { # label, expected text, executable, args...
  local label=$1 text=$2 exe=$3; shift 3
  local before after rc lines
  before=$(snapshot)
  timeout 120 "$exe" "$@" >/dev/null 2>err.txt; rc=$?
  lines=$(wc -l < err.txt)
  after=$(snapshot)
  n=$((n + 1))
  if [ "$rc" -ne 1 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$text" err.txt; then
    echo "FAIL $label: rc=$rc lines=$lines (want '$text'): $(head -c 600 err.txt)"; fail=1
  elif [ "$before" != "$after" ]; then
    echo "FAIL $label: files changed:"; diff <(echo "$before") <(echo "$after") | head -5; fail=1
  else
    echo "ok   $label: $(cat err.txt)"
  fi
}
scene() { # label, text, executable, args...: into a new directory, then into the finished run
  local label=$1 text=$2 exe=$3; shift 3
  try "$label (new dir)" "$text" "$exe" "$@" --no-progress --set run.output="$work/fresh"
  try "$label (finished run)" "$text" "$exe" "$@" --no-progress --set run.output="$work/out"
}
R() { scene "spall-run: $1" "$2" "$run" "${@:3}"; }
I() { scene "spall-impact: $1" "$2" "$impact" --preset smoke "${@:3}"; }
N() { scene "spall-nanoindent: $1" "$2" "$nano" --preset smoke "${@:3}"; }
A() { try "spall-analyze: $1" "$2" "$analyze" "${@:3}"; }

# Keys: names, types, ranges.
R "unknown key" "unknown key 'rk4.dtt'" good.ini --set rk4.dtt=1e-13
R "misspelt section" "unknown key 'latice.radius'" misspelt.ini
R "wrong type" "collider.skin: 'wide' is not a number" good.ini --set collider.skin=wide
R "nan value" "collider.skin: 'nan' is not a number" good.ini --set collider.skin=nan
R "inf value" "lattice.porosity: 'inf' is not a number" good.ini --set lattice.porosity=inf
R "out of range" "lattice.porosity" good.ini --set lattice.porosity=1.2
R "negative radius" "lattice.radius" good.ini --set lattice.radius=-5e-8
R "bad boolean" "lattice.bonds" good.ini --set lattice.bonds=maybe
R "two numbers for a vector" "lattice.size" good.ini --set "lattice.size=1e-6 1e-6"
R "fractional integer" "run.seed" good.ini --set run.seed=1.5
R "bad choice" "bond_force.lambda" good.ini --set bond_force.lambda=long
R "unknown engine" "unknown engine 'warp'" good.ini --set "engines.list=collider warp rk4"
R "material section name" "[material.x]" material_name.ini
R "material id out of range" "lattice.material" good.ini --set lattice.material=3
# Scene-file syntax.
R "missing scene file" "does_not_exist.ini" does_not_exist.ini
R "scene file is a directory" "cannot read scene file '$work/out' (a directory)" "$work/out"
R "two scene files, the second missing" "cannot read scene file" good.ini does_not_exist.ini
R "duplicate section" "duplicate section [lattice]" dup_section.ini
R "duplicate key" "duplicate key 'lattice.radius'" dup_key.ini
R "malformed header" "malformed section header" header.ini
R "key outside a section" "outside any [section]" outside.ini
R "line without =" "expected 'key = value'" noeq.ini
R "--set without a section" "expected section.key=value" good.ini --set steps=3
R "--set with an empty key" "expected section.key=value" good.ini --set lattice.=3
R "bad option" "frobnicate" good.ini --frobnicate
R "abbreviated option" "unrecognised option '--thread'" good.ini --thread 2
R "missing plugin" "cannot load plugin '/nonexistent.so'" good.ini --plugin /nonexistent.so
R "no bodies" "the scene has no bodies" nobodies.ini
R "empty engine list" "engines.list is empty" noengines.ini
# Engines listed twice, recorder paths.
R "engine listed twice" "'bond_force' is listed twice" good.ini --set "engines.list=collider bond_force bond_force rk4"
R "label listed twice" "'a' is listed twice" good.ini --set "engines.list=collider hertz_law:a hertz_law:a rk4"
R "recorder dir ../x" "vtk_recorder.dir" good.ini --set "engines.list=collider rk4 vtk_recorder" --set vtk_recorder.dir=../x
R "recorder dir a/../../x" "vtk_recorder.dir" good.ini --set "engines.list=collider rk4 vtk_recorder" --set vtk_recorder.dir=a/../../x
R "recorder dir absolute" "vtk_recorder.dir" good.ini --set "engines.list=collider rk4 vtk_recorder" --set vtk_recorder.dir=/tmp/spall_x
# Cross-key rules.
R "radius vs box" "lattice.radius" good.ini --set lattice.radius=1e-5
R "sphere larger than the box" "sphere.tip.radius" good.ini --set sphere.tip.radius=1e-6
R "zero placement direction" "sphere.tip.direction" good.ini --set sphere.tip.radius=1e-7 --set "sphere.tip.direction=0 0 0"
R "sphere material undefined" "sphere.tip.material" good.ini --set sphere.tip.radius=1e-7 --set sphere.tip.material=5
# Derived counts and memory.
R "lattice sites overflow" "sites, more than the limit" good.ini --set lattice.radius=1e-14
R "lattice count too large" "lattice.count" good.ini --set lattice.count=100000000000
R "lattice far from the origin" "lattice: sites 1.16e-07 m apart at 1e+10 m from the origin" good.ini --set "lattice.origin=1e10 0 0"
R "memory estimate" "of memory is available" good.ini --set lattice.radius=6.34e-10
R "threads wrap" "run.threads" good.ini --set run.threads=4294967297
R "--threads negative" "--threads" good.ini --threads -1
R "--threads overflow" "threads" good.ini --threads 99999999999
R "zero steps" "run.steps" good.ini --set run.steps=0
R "steps too many" "run.steps" good.ini --set run.steps=10000000000000
# Found at setup (dt is known only then): the finished run is refused before that.
S() { try "spall-run: $1 (new dir)" "$2" "$run" "${@:3}" --no-progress --set run.output="$work/fresh"
      try "spall-run: $1 (finished run)" "holds a finished run" "$run" "${@:3}" --no-progress; }
S "duration below one step" "run.duration" good.ini --set run.duration=1e-30
S "duration too many steps" "run.duration" good.ini --set run.duration=1e6
S "boundary conditions on an empty group" "boundary_conditions.groups: the scene has no body of group indenter" good.ini --set "engines.list=boundary_conditions collider rk4" --set boundary_conditions.groups=indenter
S "damper on an empty group" "local_damper.groups: the scene has no body of group indenter, so nothing is damped" good.ini --set "engines.list=collider bond_force hertz_law local_damper rk4" --set local_damper.groups=indenter
S "spall detector on an empty group" "spall_detector.groups: the scene has no body of group coating" good.ini --set "engines.list=collider bond_force hertz_law rk4 spall_detector" --set "groups.particles=particle coating" --set spall_detector.groups=coating
S "vtk frames of an empty group" "vtk_recorder.groups: the scene has no body of group indenter" good.ini --set "engines.list=collider bond_force hertz_law rk4 vtk_recorder" --set vtk_recorder.groups=indenter
S "dt above the limit" "above the critical time step estimate" good.ini --set rk4.dt=1e-9
S "stiffness past the doubles" "rk4: the critical time step estimate is 0 s" good.ini --set "engines.list=collider hertz_law rk4" --set material.0.E=1e308
S "mass below the doubles" "check the materials' E and rho" good.ini --set material.0.rho=1e-300
S "bond law past the doubles" "bond_force: the bonds of material 0 (ysz) of length 1.16e-07 m have constants beyond the range of doubles" good.ini --set material.0.E=1e308
S "bond stretch below resolution (E)" "a rupture stretch delta = 8.95216e-149 m, below 1e-8 of their length" good.ini --set material.0.E=1e290
S "bond stretch below resolution (gamma)" "check material.0.E, gamma and lambda" good.ini --set material.0.gamma=1e-14
# Particles CSV.
R "coincident spheres" "sphere 1 and sphere 0" p_coincident.ini
R "nearly coincident spheres" "closer than 0.5 times the smaller radius" p_near.ini
R "csv missing column" "missing column 'radius'" p_nocol.ini
R "csv repeated column" "twocol.csv:1: column 'radius' appears more than once in the header" p_twocol.ini
R "csv row with a value too many" "extra.csv:3: 10 values, but the header names 9 columns" p_extra.ini
R "csv text value" "bad value in column 'x'" p_text.ini
R "csv nan value" "bad value in column 'y'" p_nan.ini
R "csv negative radius" "radius must be positive" p_negative.ini
R "csv undefined material" "material 7 is not defined" p_material.ini
R "csv fixed neither 0 nor 1" "fixed_half.csv:2: column 'fixed' is 0 or 1, not 0.5" p_fixed_half.ini
R "csv huge material" "is not defined" p_material_huge.ini
R "csv huge radius" "mass that is not finite" p_radius_huge.ini
R "csv tiny radius" "tiny.csv:2: radius 1e-300 gives a mass that is not finite and positive" p_radius_tiny.ini
R "csv empty" "empty file" p_empty.ini
R "csv missing" "cannot read particle file" p_missing.ini
R "csv is a directory" "cannot read particle file '$work/out' (a directory)" p_dir.ini
R "csv undeclared group" "group.csv:2: column 'group': unknown body group 'grain' (declared: particle, indenter, projectile" p_group.ini
# Body groups.
R "undeclared body group" "lattice.group: unknown body group 'partcle'" good.ini --set lattice.group=partcle
R "tool group as lattice.group" "lattice.group: 'indenter' is a tool group" good.ini --set lattice.group=indenter
R "body group declared twice" "groups.tools: body group 'indenter' is declared twice" good.ini --set "groups.tools=indenter indenter"
# Checkpoints of another format, or damaged: refused before anything is written.
cp -r out oldformat && printf '\002' | dd of=oldformat/checkpoint.bin bs=1 seek=8 conv=notrunc status=none
cp -r out truncated && head -c 200 out/checkpoint.bin > truncated/checkpoint.bin
try "spall-run: --resume a checkpoint of format 2" "has format version 2; this build reads version 6" "$run" --resume oldformat --no-progress
try "spall-run: --resume a truncated checkpoint" "is truncated or corrupt" "$run" --resume truncated --no-progress
# Scene executables.
I "negative speed" "impact.speed" --set impact.speed=-1
I "zero angle" "impact.angle" --set impact.angle=0
I "projectile larger than the box" "impact.radius" --set impact.radius=1e-3
I "projectile given directly" "derived from [projectile]" --set sphere.projectile.radius=1e-7
try "spall-impact: unknown preset" "unknown preset 'nope'" "$impact" --preset nope --no-progress
I "projectile material undefined" "impact.material" --set impact.material=9
I "tool group in the fragments' groups" "spall_detector.groups: selects the tool group 'projectile' (groups.tools)" --set "spall_detector.groups=particle projectile"
I "all in the crater's groups" "impact_recorder.groups: selects the tool group 'indenter' (groups.tools)" --set impact_recorder.groups=all
N "fit fraction" "analysis.fit_fraction" --set analysis.fit_fraction=2
N "area choice" "analysis.area" --set analysis.area=round
N "zero indenter direction" "sphere.indenter.direction" --set "sphere.indenter.direction=0 0 0"
N "negative load" "indenter_load.p_max" --set indenter_load.p_max=-1
N "abbreviated --overwrite" "unrecognised option '--over'" --over
N "retired engine's key" "engine 'indenter_controller' was split by job" --set indenter_controller.hold_time=1
N "indenter larger than the box" "sphere.indenter.radius" --set sphere.indenter.radius=1e-5
# A valid scene into a finished run: refused unless --overwrite.
try "spall-run: rerun into a finished run" "holds a finished run" "$run" good.ini --no-progress
# --check builds the scene and writes nothing: "configuration ok" for a good scene, the error
# line for a bad one.
before=$(snapshot)
msg=$("$run" good.ini --check --set run.output="$work/fresh" 2>&1); rc=$?
n=$((n + 1))
if [ "$rc" -ne 0 ] || [ "$msg" != "spall-run: configuration ok" ] || [ "$before" != "$(snapshot)" ]; then
  echo "FAIL --check of the good scene: rc=$rc: $msg"; fail=1
else
  echo "ok   --check of the good scene: $msg"
fi
R "--check of an unknown key" "unknown key 'rk4.dtt'" good.ini --check --set rk4.dtt=1e-13
N "--check of a bad value" "lattice.porosity: 1.5 is out of range" --check --set lattice.porosity=1.5
# spall-analyze.
A "missing file" "does_not_exist.csv" does_not_exist.csv
A "incomplete run" "not part of a finished run" incomplete/ph.csv
A "left-over file" "not a file of the finished run" leftover/old.csv
A "missing column" "no column 'depth'" nodepth.csv --any-file
A "nan in the curve" "nan_ph.csv:3: column 'load'" nan_ph.csv --any-file
A "control bytes in the header" "in the header '?[2Jt,l,d0000" control_ph.csv --any-file
A "bad number" "--theta" nano/ph.csv --theta abc
A "bad area" "--area" nano/ph.csv --area round
A "unknown option" "unrecognised option '--frobnicate'" nano/ph.csv --frobnicate
A "abbreviated option" "unrecognised option '--fit'" nano/ph.csv --fit 0.5
A "two files" "more than one input file" nano/ph.csv nano/ph.csv
A "no file" "no input file" --json

echo "$n inputs"
exit $fail
