#!/usr/bin/python3
"""Damage under the default bond reading (docs/model.md §3, §11), at the thresholds the
reproduction study measured (docs/reproduction.md, docs/impact.md):

- nanoindentation, smoke block, 3 mN (first rupture near 1.2 mN on the default block): bonds
  break, and the depth recovers on unloading (|h_f| < 1 % of h_max), because at a quasi-static
  schedule the broken bonds do not let the block give way; the study finds residual depth only
  under fast fixed-step schedules, where it is dynamic lag, not a permanent impression;
- impact, smoke block, head-on: 500 m/s breaks bonds, 150 m/s (well below the 300-500 m/s
  threshold of this block) breaks none.

Usage: damage_thresholds.py NANOINDENT IMPACT WORKDIR
"""
import json
import pathlib
import subprocess
import sys

nanoindent, impact, work = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
failures = []


def run(exe, name, *sets):
    out = work / name
    cmd = [exe, "--preset", "smoke", "--no-progress", "--overwrite", "--threads", "1",
           "--set", f"run.output={out}"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return json.loads((out / "summary.json").read_text())


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


s = run(nanoindent, "indent_3mN", "indenter_load.p_max=3e-3")
check(s["broken_bonds"] > 0, f"indentation at 3 mN breaks bonds ({s['broken_bonds']})")
check(abs(s["h_f_m"]) < 0.01 * s["h_max_m"],
      f"indentation at 3 mN recovers: h_f {s['h_f_m']:.3e} m of h_max {s['h_max_m']:.3e} m")

for speed, breaks in ((500, True), (150, False)):
    s = run(impact, f"impact_{speed}", f"impact.speed={speed}")
    n = s["broken_bonds"]
    check((n > 0) == breaks, f"impact at {speed} m/s: {n} broken bonds, expected "
          + ("some" if breaks else "none"))

sys.exit(1 if failures else 0)
