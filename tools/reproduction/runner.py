"""Runs scene executables into separate run directories, at most `jobs` at a time (each
`--threads 1`, under `nice`), recording the exact command and the wall time of every run.

Small on purpose: the project's parameter-sweep driver (spall-sweep) is the place for this once
it exists; the study only needs "run these --set lists, skip what is done".
"""
import concurrent.futures as cf
import json
import os
import shutil
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("SPALL_BUILD", os.path.join(ROOT, "build", "release"))
SCENES = {"nanoindent": os.path.join(BUILD, "scenes", "spall-nanoindent"),
          "impact": os.path.join(BUILD, "scenes", "spall-impact")}


def command(scene, sets):
    cmd = ["nice", "-n", "10", SCENES[scene], "--threads", "1", "--no-progress"]
    for k, v in sets.items():
        cmd += ["--set", f"{k}={v}"]
    return cmd


def quoted(cmd):
    return " ".join(f"'{a}'" if (" " in a or not a) else a for a in cmd)


def probe_dt(scene, sets):
    """The time step the scene chooses for these settings: one step into a scratch directory."""
    with tempfile.TemporaryDirectory() as tmp:
        s = dict(sets, **{"run.output": os.path.join(tmp, "probe"), "run.steps": 1,
                          "vtk_recorder.interval": 10 ** 9})
        subprocess.run(command(scene, s), cwd=ROOT, check=True, capture_output=True)
        with open(os.path.join(tmp, "probe", "summary.json")) as f:
            return float(json.load(f)["dt_s"])


def run_one(scene, name, case, reuse):
    out = os.path.join(ROOT, case["params"]["run.output"])
    if reuse and os.path.exists(os.path.join(out, "summary.json")):
        return name, None
    # a case whose settings depend on the time step the scene picks: case["resolve"]
    sets = (case["resolve"](case, probe_dt(scene, case["params"])) if "resolve" in case
            else case["params"])
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    cmd = command(scene, sets)
    with open(os.path.join(out, "command.txt"), "w") as f:
        f.write(quoted(cmd) + "\n")
    t0 = time.time()
    with open(os.path.join(out, "log.txt"), "w") as log:
        rc = subprocess.run(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT).returncode
    wall = time.time() - t0
    with open(os.path.join(out, "wall.json"), "w") as f:
        json.dump({"wall_s": wall, "rc": rc}, f)
    if rc != 0:
        with open(os.path.join(out, "log.txt")) as f:
            print(f"  {name} FAILED (rc {rc}): {f.read()[-600:]}", flush=True)
    return name, wall


def run_all(scene, cases, jobs=2, reuse=True):
    """Runs every case (longest first, by case['cost']); returns name -> wall seconds (None when
    reused)."""
    order = sorted(cases, key=lambda n: -cases[n].get("cost", 1.0))
    walls = {}
    with cf.ThreadPoolExecutor(max_workers=jobs) as ex:
        futs = [ex.submit(run_one, scene, n, cases[n], reuse) for n in order]
        for fu in cf.as_completed(futs):
            name, wall = fu.result()
            walls[name] = wall
            print(f"  {name}: " + ("reused" if wall is None else f"{wall:.1f} s"), flush=True)
    return walls
