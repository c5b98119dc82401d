"""Particle frames of a run (the VTK recorder's .vtp files) as numpy arrays, and the Hertz
validity measure computed from them (model §4: the largest overlap / R* per contact class)."""
import glob
import os
import re

import numpy as np
from scipy.spatial import cKDTree
from vtk import vtkXMLPolyDataReader
from vtk.util.numpy_support import vtk_to_numpy

# VTK group ids of the default [groups] (summary.json body_groups; core/BodyGroups.hpp)
PARTICLE, INDENTER, PROJECTILE = 0, 1, 2


def frame_files(run_dir):
    files = glob.glob(os.path.join(run_dir, "vtk", "particles_*.vtp"))
    return sorted(files, key=lambda f: int(re.findall(r"(\d+)\.vtp$", f)[0]))


def read_frame(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    o = r.GetOutput()
    pd = o.GetPointData()
    f = {"x": vtk_to_numpy(o.GetPoints().GetData()).astype(float)}
    for name in ("id", "radius", "group", "damage", "fixed", "displacement", "velocity"):
        a = pd.GetArray(name)
        if a is not None:
            f[name] = vtk_to_numpy(a)
    return f


def overlaps(f):
    """(largest overlap / R* particle-particle, largest overlap / R* big body-particle, the
    particle id of the latter) in one frame."""
    x, r, grp = f["x"], f["radius"], f["group"]
    part = grp == PARTICLE
    xp, rp = x[part], r[part]
    pp = 0.0
    if len(xp) > 1:
        pairs = cKDTree(xp).query_pairs(2 * rp.max(), output_type="ndarray")
        if len(pairs):
            i, j = pairs[:, 0], pairs[:, 1]
            d = rp[i] + rp[j] - np.linalg.norm(xp[i] - xp[j], axis=1)
            rs = rp[i] * rp[j] / (rp[i] + rp[j])
            pp = max(0.0, float(np.max(d / rs)))
    big, big_id = 0.0, None
    for k in np.nonzero(~part)[0]:
        d = r[k] + rp - np.linalg.norm(xp - x[k], axis=1)
        rs = r[k] * rp / (r[k] + rp)
        q = d / rs
        m = int(np.argmax(q))
        if q[m] > big:
            big, big_id = float(q[m]), int(f["id"][part][m])
    return pp, big, big_id


def largest_overlaps(run_dir):
    """Largest overlap / R* over every frame of the run: dict(pp, big, frame)."""
    best = dict(pp=0.0, big=0.0, big_frame=None, frames=0)
    for k, path in enumerate(frame_files(run_dir)):
        pp, big, _ = overlaps(read_frame(path))
        best["frames"] += 1
        best["pp"] = max(best["pp"], pp)
        if big > best["big"]:
            best["big"], best["big_frame"] = big, k
    return best
