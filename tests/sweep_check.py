"""End-to-end tests of spall-sweep on a tiny sweep (2 porosities x 2 loads x 2 seeds on a
~100-particle block, pair-distance bonds, about 0.5 s of CPU per run).

usage: sweep_check.py CASE SPALL_SWEEP SPALL_NANOINDENT WORK_DIR [MPIEXEC]
CASE: tiny        8 run directories; aggregate.csv's means equal the means of the summaries
      interrupt   kill -9 after some runs finished, rerun: finished runs kept, same tables
      mpi         1 and 2 MPI ranks give the tables of the local sweep (needs MPIEXEC)
      cases       [case.NAME] sections x seeds: each case's keys reach its runs, grouped by case
      python      tools/sweep/sweep_cases.py (the studies' front end): timing, reuse, fresh
      bad         bad sweep files (the sweep's own keys, and scene keys or values the scene
                  refuses in any run): one error line, exit 1, nothing created
The reference tables of `tiny` are written to WORK_DIR/tiny; interrupt and mpi compare to them.
"""
import csv
import json
import os
import shutil
import signal
import statistics
import subprocess
import sys
import time

case, SWEEP, NANO, WORK = sys.argv[1:5]
MPIEXEC = sys.argv[5] if len(sys.argv) > 5 else None
NAMES = [f"porosity-{p}_p_max-{m}_seed-{s}" for p in ("0.05", "0.2") for m in ("0.5e-3", "1e-3")
         for s in (1, 2)]


def sweep_file(path, out, extra="", fixed="", axes="porosity = 0.05 0.2\np_max = 0.5e-3 1e-3"):
    with open(path, "w") as f:
        f.write(f"""[sweep]
executable = {NANO}
preset = smoke
output = {out}
threads = 1
{axes}
seeds = 2
{extra}
[set]
lattice.size = 0.58e-6 0.58e-6 0.464e-6
sphere.indenter.position = 0.29e-6 0.29e-6 2e-6
bond_force.lambda = pair_distance
vtk_recorder.interval = 100000000
{fixed}""")
    return path


def fresh(name):
    d = os.path.join(WORK, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    return r.returncode, r.stdout, r.stderr


def fail(msg):
    print("FAIL", msg)
    sys.exit(1)


def check_tables_equal(out, ref):
    for t in ("aggregate.csv", "runs.csv"):
        a, b = open(os.path.join(out, t)).read(), open(os.path.join(ref, t)).read()
        if a != b:
            fail(f"{out}/{t} differs from {ref}/{t}")
    print(f"ok   {out}: aggregate.csv and runs.csv equal the uninterrupted local sweep's")


def test_tiny():
    d = fresh("tiny")
    out = os.path.join(d, "out")
    rc, so, se = run([SWEEP, sweep_file(os.path.join(d, "tiny.ini"), out), "--jobs", "2"])
    if rc != 0:
        fail(f"sweep exit {rc}: {se[-2000:]}")
    dirs = sorted(x for x in os.listdir(out) if os.path.isdir(os.path.join(out, x)))
    if dirs != sorted(NAMES):
        fail(f"run directories {dirs}")
    summaries = {n: json.load(open(os.path.join(out, n, "summary.json"))) for n in NAMES}
    with open(os.path.join(out, "aggregate.csv")) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 4:
        fail(f"{len(rows)} groups in aggregate.csv, expected 4")
    checked = 0
    for row in rows:
        members = [n for n in NAMES
                   if n.startswith(f"porosity-{row['porosity']}_p_max-{row['p_max']}_")]
        for key in ("E_r_Pa", "E_s_Pa", "H_Pa", "h_max_m", "broken_bonds"):
            vals = [float(summaries[n][key]) for n in members]
            # the summary's own record of the run's parameters, not the sweep's naming
            for n in members:
                p = summaries[n]["parameters"]
                if float(p["lattice.porosity"]) != float(row["porosity"]) or \
                        float(p["indenter_load.p_max"]) != float(row["p_max"]):
                    fail(f"{n}: summary parameters do not match its group")
            mean, sd = statistics.fmean(vals), statistics.stdev(vals)
            got_mean, got_sd = float(row[key + "_mean"]), float(row[key + "_std"])
            tol = 1e-12 * max(1.0, abs(mean))
            if abs(got_mean - mean) > tol or abs(got_sd - sd) > 1e-9 * max(1.0, abs(sd)):
                fail(f"group {row['porosity']} {row['p_max']} {key}: aggregate mean/std "
                     f"{got_mean}/{got_sd}, summaries {mean}/{sd}")
            if int(row[key + "_n"]) != 2 or float(row[key + "_min"]) != min(vals) or \
                    float(row[key + "_max"]) != max(vals):
                fail(f"group {row['porosity']} {row['p_max']} {key}: n/min/max")
            checked += 1
    if "| 0.2 | 1e-3 | 2 |" not in open(os.path.join(out, "table.md")).read():
        fail("table.md lacks the group row")
    print(f"ok   8 run directories; {checked} means, std, min, max equal the summaries'")


def finished(out):
    return {n: os.stat(os.path.join(out, n, "summary.json")).st_mtime_ns for n in NAMES
            if os.path.isdir(os.path.join(out, n))}


def test_interrupt():
    d = fresh("interrupt")
    out = os.path.join(d, "out")
    ini = sweep_file(os.path.join(d, "s.ini"), out)
    p = subprocess.Popen([SWEEP, ini, "--jobs", "2", "--no-progress"], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    t0 = time.time()
    while len(finished(out)) < 3 and time.time() - t0 < 120:
        time.sleep(0.05)
    p.send_signal(signal.SIGKILL)
    p.wait()
    time.sleep(0.5)  # the children die with the sweep (PR_SET_PDEATHSIG)
    before = finished(out)
    if not 3 <= len(before) < len(NAMES):
        fail(f"{len(before)} runs finished before the kill; the test needs an interrupted sweep")
    for n in before:  # a run under its final name is complete
        for f in ("summary.json", "sweep_run.json", "ph.csv"):
            if not os.path.isfile(os.path.join(out, n, f)):
                fail(f"{n} lacks {f} after the kill")
    partial = [x for x in os.listdir(out) if x.endswith(".partial")]
    rc, so, _ = run([SWEEP, ini, "--list"])
    if so.count("finished ") != len(before):
        fail(f"--list counts {so.count('finished ')} finished, {len(before)} directories")
    rc, so, se = run([SWEEP, ini, "--jobs", "2", "--no-progress"])
    if rc != 0:
        fail(f"rerun exit {rc}: {se[-2000:]}")
    after = finished(out)
    for n, t in before.items():
        if after[n] != t:
            fail(f"{n} was recomputed by the rerun")
    if len(after) != len(NAMES) or any(x.endswith(".partial") for x in os.listdir(out)):
        fail("rerun did not complete every run")
    print(f"ok   killed with {len(before)} finished and {len(partial)} partial runs; rerun kept "
          f"the finished ones and ran {len(NAMES) - len(before)}")
    check_tables_equal(out, os.path.join(WORK, "tiny", "out"))


def test_mpi():
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    for ranks in (1, 2):
        d = fresh(f"mpi{ranks}")
        out = os.path.join(d, "out")
        ini = sweep_file(os.path.join(d, "s.ini"), out)
        rc, so, se = run([MPIEXEC, "-np", str(ranks), SWEEP, ini, "--no-progress"], env=env)
        if rc != 0:
            fail(f"mpirun -np {ranks}: exit {rc}: {se[-2000:]}")
        hosts = {json.load(open(os.path.join(out, n, "sweep_run.json")))["rank"] for n in NAMES}
        if len(hosts) != ranks:
            fail(f"{ranks} ranks, but runs were made by ranks {sorted(hosts)}")
        print(f"ok   mpirun -np {ranks}: runs made by ranks {sorted(hosts)}")
        check_tables_equal(out, os.path.join(WORK, "tiny", "out"))


def test_cases():
    """[case.NAME] sections: each case's keys reach its runs (over [set]), runs are cases x
    seeds named after the case, and the statistics group by case."""
    d = fresh("cases")
    out = os.path.join(d, "out")
    ini = sweep_file(os.path.join(d, "cases.ini"), out, axes="", fixed="""\
indenter_load.p_max = 0.5e-3
lattice.porosity = 0.1
[case.dense]
lattice.porosity = 0
[case.porous_1mN]
indenter_load.p_max = 1e-3
""")
    rc, so, se = run([SWEEP, ini, "--jobs", "2", "--no-progress"])
    if rc != 0:
        fail(f"sweep exit {rc}: {se[-2000:]}")
    want = {f"{c}_seed-{k}": (por, load, k) for c, por, load in
            (("dense", 0.0, 0.5e-3), ("porous_1mN", 0.1, 1e-3)) for k in (1, 2)}
    for name, (por, load, seed) in want.items():
        p = json.load(open(os.path.join(out, name, "summary.json")))["parameters"]
        got = (float(p["lattice.porosity"]), float(p["indenter_load.p_max"]), int(p["run.seed"]))
        if got != (por, load, seed):
            fail(f"{name}: porosity, P_max, seed {got}, expected {(por, load, seed)}")
    with open(os.path.join(out, "aggregate.csv")) as f:
        rows = {r["case"]: r for r in csv.DictReader(f)}
    if sorted(rows) != ["dense", "porous_1mN"] or any(r["H_Pa_n"] != "2" for r in rows.values()):
        fail(f"aggregate.csv groups {sorted(rows)}, n {[r['H_Pa_n'] for r in rows.values()]}")
    print(f"ok   cases x seeds: {sorted(want)}; each case's keys over [set]; grouped by case")


def test_python():
    """tools/sweep/sweep_cases.py: new runs report their wall time, finished ones None, a run
    directory of the tools' former runners (no sweep_run.json) is kept as it is, fresh reruns."""
    os.environ["SPALL_BUILD"] = os.path.dirname(os.path.dirname(os.path.dirname(SWEEP)))
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                    "tools", "sweep"))
    import sweep_cases
    d = fresh("python")
    out = os.path.join(d, "out")
    small = {"lattice.size": "0.58e-6 0.58e-6 0.464e-6",
             "sphere.indenter.position": "0.29e-6 0.29e-6 2e-6",
             "vtk_recorder.interval": 100000000, "indenter_load.p_max": 0.5e-3}
    cases = {"dense": dict(small, **{"lattice.porosity": 0}),
             "porous": dict(small, **{"lattice.porosity": 0.2})}
    os.makedirs(os.path.join(out, "legacy"))
    with open(os.path.join(out, "legacy", "summary.json"), "w") as f:
        f.write("{}")
    cases["legacy"] = dict(small)
    first = sweep_cases.run(NANO, out, cases, 2, preset="smoke")
    for n in ("dense", "porous"):
        rec = json.load(open(os.path.join(out, n, "sweep_run.json")))
        if first.get(n) != rec["wall_s"]:
            fail(f"{n}: wall {first.get(n)}, sweep_run.json {rec['wall_s']}")
    if first.get("legacy", 0) is not None or os.listdir(os.path.join(out, "legacy")) != \
            ["summary.json"]:
        fail(f"the former runner's directory was not kept: {first}")
    again = sweep_cases.run(NANO, out, cases, 2, preset="smoke")
    if again != {n: None for n in cases}:
        fail(f"rerun: {again}, expected every run reused")
    redo = sweep_cases.run(NANO, out, {"dense": cases["dense"]}, 2, fresh=True, preset="smoke")
    if not isinstance(redo.get("dense"), float):
        fail(f"fresh rerun: {redo}")
    print("ok   sweep_cases.run: new runs timed, reused ones None, the legacy run kept, fresh "
          "reruns")


def line_of(path, text):
    return next(n for n, line in enumerate(open(path), 1) if line.startswith(text))


def test_bad():
    """Each case: sweep-file text in [sweep] (or [axes]), text added to [set], and the error
    expected; keys the scene refuses must be named by the sweep file's line, before any run."""
    d = fresh("bad")
    cases = [("unknown key", "porosty = 0.1", "", "unknown key 'sweep.porosty'"),
             ("empty axis", "[axes]\nlattice.radius =", "", "empty axis"),
             ("porosity >= 1", "porosity = 0.05 1.0", "", "out of range"),
             ("negative porosity", "porosity = -0.1 0.2", "", "out of range"),
             ("seeds and seed_list", "seed_list = 3 4", "", "not both"),
             ("unknown scene key in an axis", "[axes]\nlattice.radiu = 58e-9 50e-9", "",
              "{line}: axes.lattice.radiu: unknown key 'lattice.radiu'"),
             ("value out of range in a later run", "[axes]\nlattice.radius = 58e-9 -1e-9", "",
              "{line}: axes.lattice.radius: -1e-9 is out of range"),
             ("unknown scene key in [set]", "", "engines.lisst = rk4",
              "{line}: set.engines.lisst: unknown key 'engines.lisst'"),
             ("bad choice in [set]", "", "bond_force.lambda = pair_distanse",
              "{line}: set.bond_force.lambda: 'pair_distanse' is not one of"),
             ("case key that is an axis", "[case.a]\nlattice.porosity = 0.1", "",
              "{line}: case.a.lattice.porosity: also an axis"),
             ("bad case name", "[case.a/b]\nlattice.radius = 58e-9", "", "case name 'a/b'"),
             ("unknown scene key in a case", "[case.a]\nlattice.radiu = 58e-9", "",
              "{line}: case.a.lattice.radiu: unknown key 'lattice.radiu'")]
    ok = True
    for k, (name, extra, fixed, text) in enumerate(cases):
        out = os.path.join(d, f"out{k}")
        ini = sweep_file(os.path.join(d, f"bad{k}.ini"), out, extra, fixed)
        s = open(ini).read()
        if extra.startswith("porosity"):  # replaces the axis
            s = s.replace("porosity = 0.05 0.2\n", "")
        if fixed.startswith("bond_force.lambda"):  # replaces the pinned value
            s = s.replace("bond_force.lambda = pair_distance\n", "")
        open(ini, "w").write(s)
        key = (extra.split("\n")[-1] or fixed).split("=")[0]
        text = text.format(line=f"{ini}:{line_of(ini, key)}")
        rc, so, se = run([SWEEP, ini])
        lines = se.strip().splitlines()
        good = rc == 1 and len(lines) == 1 and text in lines[0] and not os.path.exists(out)
        print(("ok  " if good else "FAIL"), f"{name}: rc={rc}: {se.strip()}")
        ok &= good
    # Bad options to a good sweep file: the same, before any run.
    out = os.path.join(d, "good_out")
    ini = sweep_file(os.path.join(d, "good.ini"), out)
    options = [(["--jobs", "0"], "--jobs: '0' is not auto or a whole number from 1 to 4096"),
               (["--jobs", "4097"], "--jobs: '4097'"), (["--jobs", "2x"], "--jobs: '2x'"),
               (["--threads", "0"], "--threads: '0' is not a whole number from 1 to 4096"),
               (["--threads", "100000"], "--threads: '100000'"),
               (["--job", "2"], "unrecognised option '--job'")]
    for args, text in options:
        rc, so, se = run([SWEEP, ini] + args)
        lines = se.strip().splitlines()
        good = rc == 1 and len(lines) == 1 and text in lines[0] and not os.path.exists(out)
        print(("ok  " if good else "FAIL"), f"{' '.join(args)}: rc={rc}: {se.strip()}")
        ok &= good
    # sweep.output an existing file: one error line, the file unchanged.
    taken = os.path.join(d, "taken")
    open(taken, "w").write("mine\n")
    rc, so, se = run([SWEEP, sweep_file(os.path.join(d, "taken.ini"), taken), "--no-progress"])
    lines = se.strip().splitlines()
    good = rc == 1 and len(lines) == 1 and f"sweep.output: cannot create directory '{taken}'" in \
        lines[0] and open(taken).read() == "mine\n"
    print(("ok  " if good else "FAIL"), f"sweep.output is a file: rc={rc}: {se.strip()}")
    ok &= good
    if not ok:
        sys.exit(1)


{"tiny": test_tiny, "interrupt": test_interrupt, "mpi": test_mpi, "bad": test_bad,
 "cases": test_cases, "python": test_python}[case]()
