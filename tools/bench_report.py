#!/usr/bin/env python3
"""The table of tools/bench.sh.

  bench_report.py --merge WORKDIR OUT.json   merges the run's pieces (Google Benchmark JSONs,
                                             peak RSS files, LAMMPS logs) into OUT.json
  bench_report.py RESULTS.json               prints the figures and the same-run ratios
"""
import json
import os
import re
import sys


def merge(work, out):
    merged = {"benchmarks": [], "peak_rss_kB": {}, "lammps": {}}
    for name in ("mem49", "mem106", "main"):
        p = os.path.join(work, name + ".json")
        if not os.path.exists(p):
            continue
        with open(p) as f:
            d = json.load(f)
        merged.setdefault("context", d["context"])  # the first process: load at the start
        merged["benchmarks"] += d["benchmarks"]
        with open(os.path.join(work, name + ".rss")) as f:
            merged["peak_rss_kB"][name] = int(f.read().split()[-1])
    p = os.path.join(work, "base.json")
    if os.path.exists(p):
        with open(p) as f:
            merged["base"] = {"benchmarks": json.load(f)["benchmarks"]}
        with open(os.path.join(work, "base.commit")) as f:
            merged["base"]["commit"] = f.read().strip()
    for ranks in ("1", "2"):
        p = os.path.join(work, f"lammps{ranks}.lmp")
        if not os.path.exists(p):
            continue
        with open(p) as f:
            log = f.read()
        m = re.search(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)
        with open(os.path.join(work, f"lammps{ranks}.rss")) as f:
            rss = int(f.read().split()[-1])
        alloc = re.search(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| \S+ \| (\S+)", log)
        merged["lammps"][ranks] = {
            "loop_s": float(m.group(1)), "steps": int(m.group(3)), "atoms": int(m.group(4)),
            "bonds": int(re.search(r"(\d+) bonds", log).group(1)), "peak_rss_kB": rss,
            "alloc_MB_per_rank": float(alloc.group(1)) if alloc else None}
    with open(out, "w") as f:
        json.dump(merged, f, indent=1)


def fmt(v, prec=3):
    if v is None:
        return "-"
    return f"{v:.{prec}g}" if abs(v) < 1000 else f"{v:.0f}"


def ratio(a, b):
    return None if a is None or b is None or b == 0 else a / b


def index(benchmarks, stat):
    runs, single = {}, {}  # (family, sites, threads) -> aggregate `stat` / single iteration run
    for b in benchmarks:
        name = b.get("run_name", b["name"]).split("/")
        args = dict(p.split(":", 1) for p in name[1:] if ":" in p)
        key = (name[0], int(args.get("sites", 0)), int(args.get("threads", 0)))
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == stat:
                runs[key] = b
        else:
            single.setdefault(key, b)
    for key, b in single.items():
        runs.setdefault(key, b)  # benchmarks without repetitions (memory, the 1M row)
    return runs


def report(path, stat):
    with open(path) as f:
        data = json.load(f)
    runs = index(data["benchmarks"], stat)

    def get(fam, sites, threads, key):
        b = runs.get((fam, sites, threads))
        return None if b is None or key not in b else b[key]

    ctx = data.get("context", {})
    load = ", ".join(f"{x:.2f}" for x in ctx.get("load_avg", []))
    print(f"spall_bench {ctx.get('date', '')}, {ctx.get('num_cpus', '?')} cpus, load average at "
          f"start {load}; {stat} of the repetitions; raw JSON: {path}")
    sizes = sorted({s for (fam, s, _) in runs if s and fam != "BM_Memory"})
    rows = [
        ("bonds + face contacts", "ns/bond", "BM_BondForce", "ns_per_bond"),
        ("HertzLaw, other pairs", "ns/evaluated pair", "BM_HertzLaw", "ns_per_evaluated"),
        ("RK4 step", "ms/step", "BM_Rk4Step", "ms_per_step"),
        ("RK4 step", "ns/particle-step", "BM_Rk4Step", "ns_per_particle_step"),
        ("Verlet step", "ms/step", "BM_VerletStep", "ms_per_step"),
        ("Verlet step", "ns/particle-step", "BM_VerletStep", "ns_per_particle_step"),
        ("RK4 step, bonds breaking", "ms/step", "BM_Rk4StepBreak", "ms_per_step"),
        ("RK4 step, bonds breaking", "ns/particle-step", "BM_Rk4StepBreak", "ns_per_particle_step"),
    ]
    head = (f"{'figure':<26}{'unit':<24}{'sites':>6}{'particles':>10}{'bonds':>9}"
            f"{'1 thread':>10}{'2 threads':>10}{'t1/t2':>7}")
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
            print(f"{label:<26}{unit:<24}{s:>4}^3{fmt(n):>10}{fmt(nb):>9}{fmt(t1):>10}"
                  f"{fmt(t2):>10}{fmt(ratio(t1, t2)):>7}")

    print()
    print("ratios (same run)")
    for s in (x for x in sizes if x != 106):
        for t in (1, 2):
            intact = get("BM_Rk4Step", s, t, "ms_per_step")
            brk = get("BM_Rk4StepBreak", s, t, "ms_per_step")
            verlet = get("BM_VerletStep", s, t, "ms_per_step")
            frac = get("BM_Rk4StepBreak", s, t, "broken_fraction")
            fr = "-" if frac is None else f"{100 * frac:.0f} %"
            alt = get("BM_Rk4BreakOverIntact", s, t, "breaking_over_intact")
            alt = "" if alt is None else f", alternating {fmt(alt)}"
            print(f"  {s}^3, {t} thread{'s' if t > 1 else ' '}: breaking/intact RK4 = "
                  f"{fmt(ratio(brk, intact))}{alt} ({fr} of the bonds break in the step),  "
                  f"RK4/Verlet = {fmt(ratio(intact, verlet))}")
    for s in sizes:
        c, o = get("BM_HertzLaw", s, 1, "candidates"), get("BM_HertzLaw", s, 1, "overlapping")
        e = get("BM_HertzLaw", s, 1, "evaluated")
        if c:
            rest = "" if e is None else (f", {fmt(e)} evaluated by hertz_law (the rest, face "
                                         "neighbours, in the bond pass)")
            print(f"  {s}^3: {fmt(c)} candidate pairs, {fmt(o)} overlapping ({100 * o / c:.0f} %)"
                  f"{rest}")

    rss = data.get("peak_rss_kB", {})
    for s in (49, 106):
        b = runs.get(("BM_Memory", s, 0))
        if b is None:
            continue
        print()
        print(f"memory, {s}^3 = {fmt(b['particles'])} particles, {fmt(b['bonds'])} bonds, RK4 "
              f"engine list, after 5 steps")
        peak = rss.get(f"mem{s}")
        if peak:
            print(f"  process peak RSS {peak / 1e3:.1f} MB = {peak * 1024 / b['particles']:.0f} "
                  f"B/particle (the whole spall_bench process, libraries included)")
        print(f"  resident growth {b['rss_MB']:.1f} MB = {b['rss_bytes_per_particle']:.0f} "
              f"B/particle = {b['rss_bytes_per_bond']:.0f} B/bond; peak growth "
              f"{b['peak_MB']:.1f} MB = {b['peak_bytes_per_particle']:.0f} B/particle")
        print(f"  theoretical (array sizes) {b['theory_MB']:.1f} MB = "
              f"{b['theory_bytes_per_particle']:.0f} B/particle = "
              f"{b['theory_bytes_per_bond']:.0f} B/bond; allocated (capacities) "
              f"{b['allocated_MB']:.1f} MB")
        if b.get("label"):
            print(f"  {b['label']}")
        print(f"  scene build + setup {b['build_s']:.2f} s")

    if 106 in sizes:
        print()
        print("scaling, 106^3 (about 1M particles) against 49^3, ns/particle-step, same run")
        for fam, name in (("BM_VerletStep", "Verlet"), ("BM_Rk4Step", "RK4")):
            for t in (1, 2):
                big = get(fam, 106, t, "ns_per_particle_step")
                small = get(fam, 49, t, "ns_per_particle_step")
                print(f"  {name:<6} {t} thread{'s' if t > 1 else ' '}: {fmt(big)} vs {fmt(small)}"
                      f" = {fmt(ratio(big, small))}x")

    lmp = data.get("lammps", {})
    if lmp:
        print()
        print("LAMMPS (bench/lammps/, 49^3 block: sine-law table bonds, fix bond/break every step,")
        print("Hertz on all pairs, velocity Verlet) against spall's 49^3 block, same run")
        hdr = f"  {'figure':<40}{'LAMMPS':>10}{'spall Verlet':>14}{'spall RK4':>11}{'Verlet/LAMMPS':>15}"
        print(hdr)
        for t in (1, 2):
            L = lmp.get(str(t))
            if not L:
                continue
            l_ns = 1e9 * L["loop_s"] / L["steps"] / L["bonds"]
            l_ms = 1e3 * L["loop_s"] / L["steps"]
            v_ms, r_ms = get("BM_VerletStep", 49, t, "ms_per_step"), get("BM_Rk4Step", 49, t, "ms_per_step")
            nb = get("BM_VerletStep", 49, t, "bonds")
            v_ns = None if v_ms is None else 1e6 * v_ms / nb
            r_ns = None if r_ms is None else 1e6 * r_ms / nb
            unit = f"{t} thread{'s' if t > 1 else ''} / rank{'s' if t > 1 else ''}"
            print(f"  {'ns per bond-step, ' + unit:<40}{fmt(l_ns):>10}{fmt(v_ns):>14}{fmt(r_ns):>11}"
                  f"{fmt(ratio(v_ns, l_ns)):>15}")
            print(f"  {'ms per step, ' + unit:<40}{fmt(l_ms):>10}{fmt(v_ms):>14}{fmt(r_ms):>11}")
        L1, m49 = lmp.get("1"), runs.get(("BM_Memory", 49, 0))
        if L1 and m49 and rss.get("mem49"):
            l_b = L1["peak_rss_kB"] * 1024 / L1["atoms"]
            s_b = rss["mem49"] * 1024 / m49["particles"]
            print(f"  {'peak RSS per particle, B (process)':<40}{fmt(l_b):>10}{'':>14}{fmt(s_b):>11}"
                  f"{'':>15}  RK4 engine list; spall/LAMMPS = {fmt(ratio(s_b, l_b))}")
        if L1 and L1.get("alloc_MB_per_rank"):
            print(f"  LAMMPS's own count (Per MPI rank memory allocation, max): "
                  f"{L1['alloc_MB_per_rank']:.1f} MB = "
                  f"{L1['alloc_MB_per_rank'] * 1e6 / L1['atoms']:.0f} B/particle")
        if L1:
            print(f"  LAMMPS block: {L1['atoms']} atoms, {L1['bonds']} bonds, {L1['steps']} steps")

    if "base" in data:
        old = index(data["base"]["benchmarks"], stat)
        print()
        print(f"before/after, 49^3: this tree against {data['base']['commit']} (built and run in the "
              f"same invocation), {stat}")
        for label, unit, fam, key in rows:
            for t in (1, 2):
                a, b = get(fam, 49, t, key), old.get((fam, 49, t), {}).get(key)
                if a is None or b is None:
                    continue
                print(f"  {label:<26}{unit:<24}{t} thread{'s' if t > 1 else ' '}: {fmt(b):>8} -> "
                      f"{fmt(a):>8}  = {fmt(ratio(b, a))}x faster")


if __name__ == "__main__":
    if sys.argv[1] == "--merge":
        merge(sys.argv[2], sys.argv[3])
    else:
        report(sys.argv[1], os.environ.get("SPALL_BENCH_STAT", "median"))
