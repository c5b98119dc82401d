#!/usr/bin/python3
"""Plot a run's load-depth curve: P (mN) against h (nm).

usage: /usr/bin/python3 tools/plots/plot_ph.py run_dir/ph.csv [--summary run_dir/summary.json]
                                               -o ph.png

ph.csv needs the columns time (s), load (N) and depth (m). With --summary, the Oliver-Pharr results
in it (SI keys S, hmax, Pmax, hc, hf, Er, H, as spall-analyze --json writes them, at the top level
or in a nested object) add the unloading fit line, h_c and the moduli; missing keys are skipped.
If ph.csv has a broken_bonds column, broken_bonds.png (broken bonds against time) is written next
to the output too.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)


def fail(message):
    sys.exit(f"{os.path.basename(sys.argv[0])}: error: {message}")


def read_columns(path, required=("time", "load", "depth"), optional=()):
    """Columns of a CSV with one header line, by name, as lists of floats."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    if not rows:
        fail(f"{path} is empty")
    header = [name.strip() for name in rows[0]]
    for name in required:
        if name not in header:
            fail(f"{path}: no column '{name}' in the header")
    wanted = [name for name in (*required, *optional) if name in header]
    columns = {name: [] for name in wanted}
    for line_no, row in enumerate(rows[1:], start=2):
        if not any(cell.strip() for cell in row):
            continue
        if len(row) != len(header):
            fail(f"{path}:{line_no}: row has {len(row)} cells, the header has {len(header)}")
        for name in wanted:
            cell = row[header.index(name)]
            try:
                columns[name].append(float(cell))
            except ValueError:
                fail(f"{path}:{line_no}: column '{name}': '{cell.strip()}' is not a number")
    return columns


def find_results(summary):
    """The first object, breadth first, that holds the stiffness S; else the top level."""
    queue = [summary]
    while queue:
        node = queue.pop(0)
        if isinstance(node, dict):
            if "S" in node:
                return node
            queue.extend(node.values())
        elif isinstance(node, list):
            queue.extend(node)
    return summary if isinstance(summary, dict) else {}


def number(results, key):
    value = results.get(key)
    return float(value) if isinstance(value, (int, float)) else None


def plot_ph(columns, results, out):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    h_nm = [h * 1e9 for h in columns["depth"]]
    P_mN = [P * 1e3 for P in columns["load"]]
    ax.plot(h_nm, P_mN, color="C0", lw=1.2, label="P-h curve")

    S, hmax, Pmax = (number(results, k) for k in ("S", "hmax", "Pmax"))
    if None not in (S, hmax, Pmax) and S > 0:
        h0 = hmax - Pmax / S  # where the fit line reaches P = 0
        ax.plot([h0 * 1e9, hmax * 1e9], [0, Pmax * 1e3], "--", color="C3", lw=1,
                label=f"unloading fit, S = {S:.4g} N/m")
        ax.plot([hmax * 1e9], [Pmax * 1e3], "o", color="C3", ms=4)
    hc = number(results, "hc")
    if hc is not None:
        ax.axvline(hc * 1e9, ls=":", color="C2", label=f"$h_c$ = {hc * 1e9:.4g} nm")
    hf = number(results, "hf")
    if hf is not None:
        ax.axvline(hf * 1e9, ls=":", color="C7", label=f"$h_f$ = {hf * 1e9:.4g} nm")
    Er, H = number(results, "Er"), number(results, "H")
    text = [s for s in (Er is not None and f"$E_r$ = {Er / 1e9:.4g} GPa",
                        H is not None and f"H = {H / 1e9:.4g} GPa") if s]

    ax.set_xlabel("depth h (nm)")
    ax.set_ylabel("load P (mN)")
    ax.set_xlim(left=min(0, *h_nm))
    ax.set_ylim(bottom=min(0, *P_mN))
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", title="\n".join(text) or None, alignment="left")
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def plot_broken_bonds(columns, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.step([t * 1e9 for t in columns["time"]], columns["broken_bonds"], where="post", color="C1")
    ax.set_xlabel("time (ns)")
    ax.set_ylabel("broken bonds")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description="Plot a run's P-h curve.")
    parser.add_argument("csv", help="ph.csv of a run")
    parser.add_argument("--summary", help="summary JSON with Oliver-Pharr results (SI units)")
    parser.add_argument("-o", "--output", required=True, help="output image, e.g. ph.png")
    args = parser.parse_args()

    columns = read_columns(args.csv, optional=("broken_bonds",))
    if not columns["load"]:
        fail(f"{args.csv} has no data rows")
    results = {}
    if args.summary:
        try:
            with open(args.summary) as f:
                results = find_results(json.load(f))
        except OSError as e:
            fail(f"cannot read {args.summary}: {e.strerror}")
        except json.JSONDecodeError as e:
            fail(f"{args.summary} is not valid JSON: {e}")

    plot_ph(columns, results, args.output)
    written = [args.output]
    if "broken_bonds" in columns:
        bonds_out = os.path.join(os.path.dirname(args.output), "broken_bonds.png")
        plot_broken_bonds(columns, bonds_out)
        written.append(bonds_out)
    print("wrote " + ", ".join(written))


if __name__ == "__main__":
    main()
