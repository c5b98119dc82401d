#!/usr/bin/env bash
# Builds spall_bench (Release) if needed, runs it and prints the figures and the ratios measured in
# the same run (2-thread speedup, breaking/intact, RK4/Verlet). The machine may be shared and
# noisy: trust the ratios more than the absolute figures, and check the load printed at the top.
#
#   tools/bench.sh [results.json] [extra spall_bench / Google Benchmark flags...]
#
# The raw Google Benchmark JSON goes to the first argument (default bench/results.json). The build
# directory is $SPALL_BENCH_BUILD (default build-bench/ in the source tree). To only reprint the
# table of an earlier run: SPALL_BENCH_REPORT_ONLY=1 tools/bench.sh old.json. Each benchmark runs
# 3 repetitions; the table shows their median (SPALL_BENCH_STAT=min for the fastest repetition).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/bench/results.json}
[ $# -gt 0 ] && shift
build=${SPALL_BENCH_BUILD:-$root/build-bench}

if [ -z "${SPALL_BENCH_REPORT_ONLY:-}" ]; then
  # Configure every time (cheap when nothing changed): new OPTIONAL cmake fragments get picked up.
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
  cmake --build "$build" -j"$(nproc)" --target spall_bench >/dev/null
  mkdir -p "$(dirname "$out")"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
  log=$(mktemp)
  if ! "$build/bench/spall_bench" --benchmark_out="$out" --benchmark_out_format=json "$@" >"$log" 2>&1; then
    cat "$log" >&2
    rm -f "$log"
    exit 1
  fi
  rm -f "$log"
  echo "load after:  $(cut -d' ' -f1-3 /proc/loadavg)"
fi

SPALL_BENCH_STAT=${SPALL_BENCH_STAT:-median} /usr/bin/python3 - "$out" <<'EOF'
import json, os, sys

path = sys.argv[1]
stat = os.environ["SPALL_BENCH_STAT"]
with open(path) as f:
    data = json.load(f)
runs, single = {}, {}  # (family, sites, threads) -> aggregate `stat` / single iteration run
for b in data["benchmarks"]:
    name = b.get("run_name", b["name"]).split("/")
    args = dict(p.split(":", 1) for p in name[1:] if ":" in p)
    key = (name[0], int(args.get("sites", 0)), int(args.get("threads", 0)))
    if b.get("run_type") == "aggregate":
        if b.get("aggregate_name") == stat:
            runs[key] = b
    else:
        single.setdefault(key, b)
for key, b in single.items():
    runs.setdefault(key, b)  # benchmarks without repetitions (memory)

def get(fam, sites, threads, key):
    b = runs.get((fam, sites, threads))
    return None if b is None or key not in b else b[key]

def fmt(v, prec=3):
    if v is None:
        return "-"
    return f"{v:.{prec}g}" if abs(v) < 1000 else f"{v:.0f}"

def ratio(a, b):
    return None if a is None or b is None or b == 0 else a / b

ctx = data.get("context", {})
load = ", ".join(f"{x:.2f}" for x in ctx.get("load_avg", []))
print(f"spall_bench {ctx.get('date', '')}, {ctx.get('num_cpus', '?')} cpus, load average at start "
      f"{load}; {stat} of the repetitions; raw JSON: {path}")
sizes = sorted({s for (_, s, _) in runs if s and _ != "BM_Memory"})
rows = [
    ("BondForce::addForces", "ns/bond", "BM_BondForce", "ns_per_bond"),
    ("HertzLaw::addForces", "ns/candidate pair", "BM_HertzLaw", "ns_per_candidate"),
    ("HertzLaw::addForces", "ns/overlapping contact", "BM_HertzLaw", "ns_per_contact"),
    ("RK4 step", "ms/step", "BM_Rk4Step", "ms_per_step"),
    ("RK4 step", "ns/particle-step", "BM_Rk4Step", "ns_per_particle_step"),
    ("Verlet step", "ms/step", "BM_VerletStep", "ms_per_step"),
    ("Verlet step", "ns/particle-step", "BM_VerletStep", "ns_per_particle_step"),
    ("RK4 step, bonds breaking", "ms/step", "BM_Rk4StepBreak", "ms_per_step"),
    ("RK4 step, bonds breaking", "ns/particle-step", "BM_Rk4StepBreak", "ns_per_particle_step"),
]
head = f"{'figure':<26}{'unit':<24}{'sites':>6}{'particles':>10}{'bonds':>9}{'1 thread':>10}{'2 threads':>10}{'t1/t2':>7}"
print()
print(head)
print("-" * len(head))
for label, unit, fam, key in rows:
    for s in sizes:
        t1, t2 = get(fam, s, 1, key), get(fam, s, 2, key)
        if t1 is None and t2 is None:
            continue
        n = get(fam, s, 1, "particles") or get(fam, s, 2, "particles")
        nb = get(fam, s, 1, "bonds") or get(fam, s, 2, "bonds")
        print(f"{label:<26}{unit:<24}{s:>4}^3{fmt(n):>10}{fmt(nb):>9}{fmt(t1):>10}{fmt(t2):>10}{fmt(ratio(t1, t2)):>7}")

print()
print("ratios (same run)")
for s in sizes:
    for t in (1, 2):
        intact, brk = get("BM_Rk4Step", s, t, "ms_per_step"), get("BM_Rk4StepBreak", s, t, "ms_per_step")
        verlet = get("BM_VerletStep", s, t, "ms_per_step")
        frac = get("BM_Rk4StepBreak", s, t, "broken_fraction")
        fr = "-" if frac is None else f"{100 * frac:.0f} %"
        print(f"  {s}^3, {t} thread{'s' if t > 1 else ' '}: breaking/intact RK4 = {fmt(ratio(brk, intact))}"
              f" ({fr} of the bonds break in the step),  RK4/Verlet = {fmt(ratio(intact, verlet))}")
for s in sizes:
    c, o = get("BM_HertzLaw", s, 1, "candidates"), get("BM_HertzLaw", s, 1, "overlapping")
    if c:
        print(f"  {s}^3: {fmt(c)} candidate pairs, {fmt(o)} overlapping ({100 * o / c:.0f} %)")

big = max(sizes) if sizes else None
v1 = get("BM_VerletStep", big, 1, "ms_per_step") if big else None
n1 = get("BM_VerletStep", big, 1, "particles") if big else None
if v1 and n1:
    print(f"  Verlet, {fmt(n1)} particles, 1 thread: {v1:.1f} ms/step = {v1 * 86000 / n1:.1f} ms scaled to 86k"
          f" (DESIGN.md: spall ~5 ms, LAMMPS ~25 ms; ratio to 5 ms: {v1 * 86000 / n1 / 5:.2f})")

for (fam, s, _), b in sorted(runs.items()):
    if fam != "BM_Memory":
        continue
    print()
    print(f"memory, {s}^3 = {fmt(b['particles'])} particles, {fmt(b['bonds'])} bonds, RK4 engine list, after 5 steps")
    print(f"  resident growth {b['rss_MB']:.1f} MB = {b['rss_bytes_per_particle']:.0f} B/particle"
          f" = {b['rss_bytes_per_bond']:.0f} B/bond; peak {b['peak_MB']:.1f} MB"
          f" = {b['peak_bytes_per_particle']:.0f} B/particle")
    print(f"  theoretical (array sizes) {b['theory_MB']:.1f} MB = {b['theory_bytes_per_particle']:.0f} B/particle"
          f" = {b['theory_bytes_per_bond']:.0f} B/bond; allocated (capacities) {b['allocated_MB']:.1f} MB")
    if b.get("label"):
        print(f"  {b['label']}")
    print(f"  scene build + setup {b['build_s']:.2f} s")
EOF
