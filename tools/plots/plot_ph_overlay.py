#!/usr/bin/python3
"""Overlay the P-h curves of several runs (like thesis Figs. 6.9 and 6.13).

usage: /usr/bin/python3 tools/plots/plot_ph_overlay.py a/ph.csv b/ph.csv ...
                                [-l LABEL -l LABEL ...] [--title TEXT] -o overlay.png

Labels are given in the order of the files; without them each curve is labelled with the name of
the directory that holds its ph.csv (the run directory).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

from plot_ph import fail, read_columns  # noqa: E402  (same directory as this script)


def main():
    parser = argparse.ArgumentParser(description="Overlay the P-h curves of several runs.")
    parser.add_argument("csv", nargs="+", help="ph.csv files")
    parser.add_argument("-l", "--label", action="append", default=[],
                        help="label of the next file (repeat once per file)")
    parser.add_argument("--title", help="figure title")
    parser.add_argument("-o", "--output", required=True, help="output image, e.g. overlay.png")
    args = parser.parse_args()
    if args.label and len(args.label) != len(args.csv):
        fail(f"{len(args.label)} labels for {len(args.csv)} files (give one per file or none)")
    labels = args.label or [
        os.path.basename(os.path.dirname(os.path.abspath(path))) for path in args.csv]

    fig, ax = plt.subplots(figsize=(6, 4.5))
    h_min = P_min = 0.0  # keep the origin in view; depth turns negative if the indenter flies off
    for path, label in zip(args.csv, labels):
        columns = read_columns(path)
        h_nm = [h * 1e9 for h in columns["depth"]]
        P_mN = [P * 1e3 for P in columns["load"]]
        ax.plot(h_nm, P_mN, lw=1.2, label=label)
        h_min, P_min = min(h_min, *h_nm), min(P_min, *P_mN)
    ax.set_xlabel("depth h (nm)")
    ax.set_ylabel("load P (mN)")
    ax.set_xlim(left=h_min)
    ax.set_ylim(bottom=P_min)
    ax.grid(alpha=0.3)
    ax.legend()
    if args.title:
        ax.set_title(args.title)
    fig.tight_layout()
    fig.savefig(args.output, dpi=150)
    plt.close(fig)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
