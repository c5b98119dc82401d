"""The thesis's nanoindentation claims (model §11) and the verdict
of one set of runs on each: reproduced, or missed by how much.

A claim is judged on the runs of one reading and schedule: `base` (5 mN, 15 %, seed 1),
`p1`, `p3` (1 and 3 mN), and `por` (porosity in % -> run), any of which may be missing.
"""
import math

import numpy as np

E_RANGE = (62.0, 100.0)  # thesis Table 6.1, this model, porosity 5-30 % [GPa]
H_RANGE = (4.1, 11.4)
POP_FROM = (2.0, 3.0)  # "pop-in events from about 2 mN" (thesis 6.2.1, Fig. 6.10) [mN]
DEPRESSION = 0.05  # permanent depression: h_f at least this fraction of h_max


def log_distance(x, lo, hi):
    if x is None or x <= 0:
        return math.inf
    return 0.0 if lo <= x <= hi else min(abs(math.log(x / lo)), abs(math.log(x / hi)))


def table_distance(m):
    """How far (sum of log distances of E_s and H to Table 6.1's ranges) a run lies."""
    if not m or m.get("E_s") is None or m.get("H") is None:
        return math.inf
    return log_distance(m["E_s"], *E_RANGE) + log_distance(m["H"], *H_RANGE)


def f3(x):
    return "—" if x is None else f"{x:.3g}"


def pop_in_claim(base):
    if base is None:
        return "not run", None
    if not base["pop_ins"]:
        first = base["first_rupture_load"]
        return (f"no pop-in up to {base['p_max']:g} mN (" +
                (f"first rupture at {f3(first)} mN)" if first is not None else
                 "no bond breaks)"), False)
    p = base["pop_in_loads"][0]
    ok = POP_FROM[0] <= p <= POP_FROM[1]
    loads = ", ".join(f"{x:.2f}" for x in base["pop_in_loads"][:5])
    txt = (f"{base['pop_ins']} pop-in(s) at {loads} mN, {base['collapses']} of them a collapse "
           f"(first rupture {f3(base['first_rupture_load'])} mN)")
    if not ok:
        txt += f"; first pop-in {p - 2.0:+.2f} mN from 2 mN"
    return txt, ok


def fracture_claim(base, p3):
    if base is None:
        return "not run", None
    txt = (f"5 mN: last-increment stiffness ratio {f3(base['flat_ratio'])}, "
           f"{f3(base.get('hold_creep'))} nm and {base.get('hold_bonds', 0)} bonds during the "
           "hold at P_max")
    ok = bool(base["sustained_fracture"])
    if p3 is not None:
        txt += f"; 3 mN: ratio {f3(p3['flat_ratio'])}"
        ok = ok and not p3["sustained_fracture"]
    if not ok:
        txt += "; the curve does not flatten (ratio >= 0.5)" if not base["sustained_fracture"] \
            else "; it flattens at 3 mN already"
    return txt, ok


def depression_claim(base):
    if base is None:
        return "not run", None
    hf, hm = base["h_f"], base["h_max"]
    if hf is None:
        return f"h_f not measured ({base['error']})", None
    ok = hf >= DEPRESSION * hm
    txt = (f"h_f {f3(hf)} nm of h_max {f3(hm)} nm; surface particles under the indenter "
           f"{f3(base['depression'])} nm below their start")
    if not ok:
        txt += f"; missed: h_f < {DEPRESSION * 100:.0f} % of h_max"
    return txt, ok


def pmax_claim(p1, p3, base):
    runs = [(1, p1), (3, p3), (5, base)]
    if any(m is None for _, m in runs):
        return "not run", None
    E = [m["E_s"] for _, m in runs]
    H = [m["H"] for _, m in runs]
    txt = "E_s " + " / ".join(f3(e) for e in E) + ", H " + " / ".join(f3(h) for h in H) + \
          " GPa at 1 / 3 / 5 mN"
    if None in E or None in H:
        return txt + " (not all analysable)", None
    ok = E[0] < E[1] < E[2] and H[0] < H[1] < H[2]
    return txt, ok


def porosity_claim(por):
    pts = sorted((p, m) for p, m in por.items() if m is not None and m["E_s"] is not None
                 and m["H"] is not None)
    if len(pts) < 2:
        return "not run", None
    p = np.array([x[0] for x in pts], float)
    E = np.array([x[1]["E_s"] for x in pts])
    H = np.array([x[1]["H"] for x in pts])
    sE, sH = np.polyfit(p, E, 1)[0], np.polyfit(p, H, 1)[0]
    txt = (f"{len(pts)} porosities {p.min():g}-{p.max():g} %: E_s {f3(E[0])} -> {f3(E[-1])}, "
           f"H {f3(H[0])} -> {f3(H[-1])} GPa; slopes {sE:+.3g} and {sH:+.3g} GPa per %")
    return txt, bool(sE < 0 and sH < 0)


def table_claim(por):
    pts = sorted((p, m) for p, m in por.items() if m is not None and m["E_s"] is not None
                 and m["H"] is not None)
    if not pts:
        return "not run", None
    E = [m["E_s"] for _, m in pts]
    H = [m["H"] for _, m in pts]
    inside = all(E_RANGE[0] <= e <= E_RANGE[1] for e in E) and \
        all(H_RANGE[0] <= h <= H_RANGE[1] for h in H)
    txt = (f"porosity {', '.join(f'{p:g}' for p, _ in pts)} %: E_s {min(E):.3g}-{max(E):.3g} "
           f"GPa, H {min(H):.3g}-{max(H):.3g} GPa")
    if not inside:
        rE = [ratio_to_range(x, E_RANGE) for x in E]
        rH = [ratio_to_range(x, H_RANGE) for x in H]
        txt += (f"; {min(rE):.2g}-{max(rE):.2g} times the nearest end of the table's E range, "
                f"{min(rH):.2g}-{max(rH):.2g} times its H range's")
    return txt, inside


def ratio_to_range(x, rng):
    """x over the nearest end of the range (1 inside it)."""
    lo, hi = rng
    return x / hi if x > hi else (x / lo if x < lo else 1.0)


CLAIMS = (
    ("pop-ins from just over 2 mN (6.2.1, Fig. 6.10)", lambda r: pop_in_claim(r["base"])),
    ("sustained fracture near 5 mN (Fig. 6.10)",
     lambda r: fracture_claim(r["base"], r.get("p3"))),
    ("permanent depression after unloading (Figs. 6.3, 6.5)",
     lambda r: depression_claim(r["base"])),
    ("E and H rise with P_max up to 5 mN (Figs. 6.11, 6.12)",
     lambda r: pmax_claim(r.get("p1"), r.get("p3"), r["base"])),
    ("E and H fall with porosity (Figs. 6.14, 6.15)", lambda r: porosity_claim(r["por"])),
    ("Table 6.1: E 62-100 GPa, H 4.1-11.4 GPa over 5-30 %", lambda r: table_claim(r["por"])),
)


def verdicts(runs):
    """[(claim, text, ok)] for one reading's runs."""
    return [(name, *judge(runs)) for name, judge in CLAIMS]
