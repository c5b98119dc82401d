#!/usr/bin/python3
"""Figures of a spall-sweep result directory (runs.csv, aggregate.csv), after thesis Figs.
6.7/6.8 (per-seed scatter), 6.11/6.12 (E, H vs P_max), 6.14/6.15 (E, H vs porosity), 6.16/6.17
(literature comparison) and 6.18 (E vs H against the experiments of Table 6.1).

usage: /usr/bin/python3 tools/plots/plot_sweep.py OUT_DIR [-o FIG_DIR]

E is the sample modulus E_s (the thesis's E); the experimental values come from
tools/sweep/thesis_table_6_1.csv. Writes sweep_*.png into FIG_DIR (default OUT_DIR).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TABLE = os.path.join(os.path.dirname(HERE), "sweep", "thesis_table_6_1.csv")
QUANT = {"E": ("E_s_Pa", "E_s (GPa)", 1e-9), "H": ("H_Pa", "H (GPa)", 1e-9)}


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def num(x):
    return float(x) if x not in ("", None) else None


def groups_by(agg, x_axis, line_axis):
    """{line value: [(x, row), ...]} sorted by x."""
    out = {}
    for row in agg:
        key = row.get(line_axis, "")
        out.setdefault(key, []).append((float(row[x_axis]), row))
    return {k: sorted(v, key=lambda t: t[0]) for k, v in out.items()}


def errorbar_plot(agg, x_axis, line_axis, q, xscale, xlabel, label_fmt, path, title):
    key, ylabel, scale = QUANT[q]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for line, pts in groups_by(agg, x_axis, line_axis).items():
        pts = [(x, r) for x, r in pts if num(r[key + "_mean"]) is not None]
        if not pts:
            continue
        ax.errorbar([x * xscale for x, _ in pts], [num(r[key + "_mean"]) * scale for _, r in pts],
                    yerr=[num(r[key + "_std"]) * scale for _, r in pts], marker="o", capsize=3,
                    label=label_fmt(line) if line else None)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel + ", mean ± std over seeds")
    ax.set_title(title, fontsize=9)
    if line_axis in agg[0]:
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def seed_scatter(runs, agg, figdir):
    """Figs. 6.7/6.8: every seed's E and H with the group mean, one column per group."""
    labels = [k for k in ("porosity", "p_max") if k in runs[0]]
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    names = []
    for gi, g in enumerate(agg):
        members = [r for r in runs if all(r[k] == g[k] for k in labels)]
        names.append(" ".join(g[k] for k in labels))
        for ax, q in zip(axes, "EH"):
            key, ylabel, scale = QUANT[q]
            ys = [num(r[key]) * scale for r in members if num(r[key]) is not None]
            ax.scatter([gi] * len(ys), ys, s=14, color="tab:blue")
            if num(g[key + "_mean"]) is not None:
                ax.plot([gi - 0.3, gi + 0.3], [num(g[key + "_mean"]) * scale] * 2, color="red")
            ax.set_ylabel(ylabel)
    for ax, q in zip(axes, "EH"):
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels(names, rotation=90, fontsize=6)
        ax.set_title(f"{q} of every seed (dots) and the mean (red); groups: {' '.join(labels)}",
                     fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "sweep_seeds.png"), dpi=120)
    plt.close(fig)


def literature(agg, table, figdir):
    """Figs. 6.16/6.17: each reference's range as a set, the sweep's group means in red."""
    exp = [r for r in table if r["kind"] == "experiment"]
    model = [r for r in table if r["kind"] == "model"]
    for q, lo, hi in (("E", "E_min_GPa", "E_max_GPa"), ("H", "H_min_GPa", "H_max_GPa")):
        key, ylabel, scale = QUANT[q]
        sets = sorted(exp, key=lambda r: (float(r[lo]) + float(r[hi])) / 2)
        fig, ax = plt.subplots(figsize=(8, 4))
        xs = list(range(len(sets)))
        for x, r in zip(xs, sets):
            a, b = float(r[lo]), float(r[hi])
            ax.plot([x, x], [a, b], color="k", lw=3, solid_capstyle="butt")
            ax.scatter([x, x] if a != b else [x], [a, b] if a != b else [a], color="k", s=12)
        exp_mean = sum((float(r[lo]) + float(r[hi])) / 2 for r in sets) / len(sets)
        ax.axhline(exp_mean, color="k", ls="--", lw=0.8, label=f"experiments, mean {exp_mean:.3g}")
        xm = len(sets)
        means = [num(g[key + "_mean"]) * scale for g in agg if num(g[key + "_mean"]) is not None]
        ax.scatter([xm] * len(means), means, color="red", s=14, label="this sweep (group means)")
        if means:
            m = sum(means) / len(means)
            ax.axhline(m, color="red", ls="--", lw=0.8, label=f"this sweep, mean {m:.3g}")
        for r in model:
            ax.plot([xm + 1, xm + 1], [float(r[lo]), float(r[hi])], color="tab:orange", lw=3,
                    label="thesis DEM model (range)")
        ax.set_xticks(xs + [xm, xm + 1])
        ax.set_xticklabels([r["reference"] for r in sets] + ["this sweep", "thesis DEM"],
                           rotation=45, ha="right", fontsize=8)
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3, axis="y")
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, f"sweep_literature_{q}.png"), dpi=120)
        plt.close(fig)


def e_vs_h(agg, table, figdir):
    """Fig. 6.18: E against H, the experiments' ranges as boxes or points."""
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    for r in table:
        e0, e1, h0, h1 = (float(r[k]) for k in ("E_min_GPa", "E_max_GPa", "H_min_GPa", "H_max_GPa"))
        color = "tab:orange" if r["kind"] == "model" else "k"
        if e0 == e1 and h0 == h1:
            ax.scatter([h0], [e0], color=color, marker="s", s=18)
        else:
            ax.add_patch(plt.Rectangle((h0, e0), h1 - h0, e1 - e0, fill=False, ec=color, lw=1))
        ax.annotate(r["reference"], ((h0 + h1) / 2, (e0 + e1) / 2), fontsize=6, color=color)
    ke, _, se = QUANT["E"]
    kh, _, sh = QUANT["H"]
    pts = [(num(g[kh + "_mean"]) * sh, num(g[ke + "_mean"]) * se) for g in agg
           if num(g[ke + "_mean"]) is not None and num(g[kh + "_mean"]) is not None]
    ax.scatter([p[0] for p in pts], [p[1] for p in pts], color="red", s=16,
               label="this sweep (group means)")
    ax.set_xlabel("H (GPa)")
    ax.set_ylabel("E_s (GPa)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax.autoscale()
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "sweep_E_vs_H.png"), dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", help="sweep output directory (sweep.output)")
    ap.add_argument("-o", "--figdir", help="where to write the figures (default: OUT)")
    a = ap.parse_args()
    figdir = a.figdir or a.out
    os.makedirs(figdir, exist_ok=True)
    runs = read_csv(os.path.join(a.out, "runs.csv"))
    agg = read_csv(os.path.join(a.out, "aggregate.csv"))
    table = read_csv(TABLE)
    if not runs:
        raise SystemExit("plot_sweep.py: no finished runs in " + a.out)
    mm = lambda v: f"P_max {float(v) * 1e3:g} mN"  # noqa: E731
    pc = lambda v: f"porosity {float(v) * 100:g} %"  # noqa: E731
    for q, fig in (("E", "6.14"), ("H", "6.15")):
        if "porosity" in agg[0]:
            errorbar_plot(agg, "porosity", "p_max", q, 100, "porosity (%)", mm,
                          os.path.join(figdir, f"sweep_{q}_vs_porosity.png"),
                          f"{q} vs porosity (thesis Fig. {fig})")
    for q, fig in (("E", "6.11"), ("H", "6.12")):
        if "p_max" in agg[0]:
            errorbar_plot(agg, "p_max", "porosity", q, 1e3, "P_max (mN)", pc,
                          os.path.join(figdir, f"sweep_{q}_vs_p_max.png"),
                          f"{q} vs indenter force (thesis Fig. {fig})")
    seed_scatter(runs, agg, figdir)
    literature(agg, table, figdir)
    e_vs_h(agg, table, figdir)
    print("plot_sweep.py: figures in", figdir)


if __name__ == "__main__":
    main()
