#!/usr/bin/env python3
"""Writes a LAMMPS data file and bond table for the spall benchmark block (bench/spall_bench.cpp).

Same physics and sizes as BM_VerletStep / BM_Rk4StepBreak: YSZ (E 200 GPa, nu 0.25, rho 6060,
gamma 1.4 J/m^2, lambda 0.52 nm), R = 58 nm on a primitive cubic lattice a = 2R, 15 % of the
sites deleted (Python's seeded RNG, not spall's: same statistics, not the same sites),
26-neighbour bonds of three types (face, edge, corner: b0 = a, sqrt2 a, sqrt3 a), the sine law
of docs/model.md §3 as a bond table per type (spall's default pair_distance reading: L = b0), random
displacements of +-0.05 delta (face bond) and velocities of +-0.5 m/s.

  make_block.py SITES STRETCH OUT_PREFIX     (STRETCH: isotropic u_face / delta, 0 = intact)
writes OUT_PREFIX.data and OUT_PREFIX.table (units si).
"""
import math
import os
import random
import sys

sites, stretch, prefix = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
E, nu, rho, gamma, lam = 200e9, 0.25, 6060.0, 1.4, 0.52e-9
R = 58e-9
a = 2 * R
area = (2 * R) ** 2


def law(length):
    """(A sigma*, delta, k0) of docs/model.md §3 with L = length (eqs. 4.11, 4.12; k0 = A sigma* pi / delta)."""
    sigma = math.sqrt(gamma * E / (2 * length))
    delta = math.sqrt(math.pi ** 2 * gamma * length / (2 * E))
    return area * sigma, delta, area * sigma * math.pi / delta


# spall's default reading (pair_distance): L = each bond's b0, so face, edge and corner bonds have
# their own constants; READING=atomic in the environment takes the material's lambda instead.
atomic = os.environ.get("READING") == "atomic"
laws = {t: law(lam if atomic else math.sqrt(t) * a) for t in (1, 2, 3)}
delta = laws[1][1]  # the face bond's: displacements and stretch are in its units
mass = rho * a ** 3
density = mass / (4.0 / 3.0 * math.pi * R ** 3)  # LAMMPS sphere: mass = density * volume

rng = random.Random(1)
n_sites = sites ** 3
deleted = set(rng.sample(range(n_sites), round(0.15 * n_sites)))
index = {}
atoms = []
centre = 0.5 * sites * a
strain = stretch * delta / a
for iz in range(sites):
    for iy in range(sites):
        for ix in range(sites):
            s = ix + sites * (iy + sites * iz)
            if s in deleted:
                continue
            p = [(c + 0.5) * a for c in (ix, iy, iz)]
            p = [centre + (1 + strain) * (c - centre) + 0.05 * delta * (2 * rng.random() - 1) for c in p]
            v = [0.5 * (2 * rng.random() - 1) for _ in range(3)]
            index[(ix, iy, iz)] = len(atoms) + 1
            atoms.append((p, v))
bonds = []
for (ix, iy, iz), me in index.items():
    for dz in (0, 1):
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                if not (dz > 0 or (dz == 0 and (dy > 0 or (dy == 0 and dx > 0)))):
                    continue
                other = index.get((ix + dx, iy + dy, iz + dz))
                if other:
                    bonds.append((abs(dx) + abs(dy) + abs(dz), me, other))

lo, hi = -0.1 * sites * a, 1.1 * sites * a
with open(prefix + ".data", "w") as f:
    f.write(f"spall benchmark block {sites}^3, stretch {stretch} delta\n\n")
    f.write(f"{len(atoms)} atoms\n{len(bonds)} bonds\n1 atom types\n3 bond types\n")
    f.write("\n")
    for ax in "xyz":
        f.write(f"{lo:.9e} {hi:.9e} {ax}lo {ax}hi\n")
    f.write("\nAtoms # hybrid sphere bond\n\n")  # id type x y z diameter density molecule
    for k, (p, v) in enumerate(atoms, 1):
        f.write(f"{k} 1 {p[0]:.12e} {p[1]:.12e} {p[2]:.12e} {2 * R:.6e} {density:.6f} 1\n")
    f.write("\nVelocities\n\n")
    for k, (p, v) in enumerate(atoms, 1):
        f.write(f"{k} {v[0]:.6f} {v[1]:.6f} {v[2]:.6f} 0 0 0\n")
    f.write("\nBonds\n\n")
    for k, (t, i, j) in enumerate(bonds, 1):
        f.write(f"{k} {t} {i} {j}\n")

# F > 0 repulsive (LAMMPS): compression k0 |u|, tension -A sigma* sin(pi u / delta), 0 past delta.
n = 2001
with open(prefix + ".table", "w") as f:
    for t, b0 in ((1, a), (2, math.sqrt(2) * a), (3, math.sqrt(3) * a)):
        a_sigma, delta, k0 = laws[t]
        r_lo, r_hi = b0 - 20 * delta, b0 + 3 * delta
        f.write(f"SINE{t}\nN {n}\n\n")
        for k in range(n):
            r = r_lo + (r_hi - r_lo) * k / (n - 1)
            u = r - b0
            if u < 0:
                F, e = -k0 * u, 0.5 * k0 * u * u
            elif u <= delta:
                F = -a_sigma * math.sin(math.pi * u / delta)
                e = a_sigma * delta / math.pi * (1 - math.cos(math.pi * u / delta))
            else:
                F, e = 0.0, 2 * a_sigma * delta / math.pi
            f.write(f"{k + 1} {r:.12e} {e:.9e} {F:.9e}\n")
        f.write("\n")
with open(prefix + ".vars", "w") as f:  # LAMMPS "include" file with the derived numbers
    for t in (1, 2, 3):
        f.write(f"variable rmax{t} equal {math.sqrt(t) * a + laws[t][1]:.12e}\n")
print(f"{len(atoms)} atoms, {len(bonds)} bonds, face bond delta {laws[1][1]:.4e} m, "
      f"k0 {laws[1][2]:.4e} N/m ({'atomic' if atomic else 'pair_distance'} reading)")
