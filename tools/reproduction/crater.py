"""Damage geometry of an impacted block from its first and last particle frames (initial position
= final position - displacement) and ruptures.csv:

- components over intact bonds (the initial lattice neighbours closer than 1.01 sqrt(3) a, less
  the broken pairs): the block is every component holding a fixed particle; the others are
  detached fragments (size >= 2) and free particles.
- height map on the lattice columns (a x a): h0 = initial top (centre + R) of each column,
  h1 = final top of what fills it: the block's particles and loose rubble (detached particles
  still below the original top plane z_s); detached particles above z_s are ejecta.
- crater depth = max over columns of h0 - h1; crater volume = sum of a^2 max(0, h0 - h1)
  (material displaced below the original surface); lip = block material raised above the
  original top plane z_s: largest height above it and sum of a^2 max(0, height - z_s).
- back face: largest downward displacement of an original bottom-layer particle of the block
  (bulge), and whether a column of the footprint lost all its block particles (perforation).
"""
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

import frames as fr


def state(run_dir):
    files = fr.frame_files(run_dir)
    last = fr.read_frame(files[-1])
    part = last["group"] == fr.PARTICLE
    d = {k: v[part] for k, v in last.items()}
    d["x0"] = d["x"] - d["displacement"]
    d["body"] = {k: v[~part] for k, v in last.items()}
    return d


def components(d, rup):
    """Labels of the connected components over intact bonds, and the block mask."""
    x0, ids = d["x0"], d["id"]
    a = 2 * float(d["radius"].max())
    pairs = cKDTree(x0).query_pairs(1.01 * np.sqrt(3) * a, output_type="ndarray")
    broken = set()
    if len(rup.get("id_a", [])):
        broken = {(min(p, q), max(p, q)) for p, q in zip(rup["id_a"].astype(np.int64),
                                                         rup["id_b"].astype(np.int64))}
    keep = [k for k, (i, j) in enumerate(pairs)
            if (min(ids[i], ids[j]), max(ids[i], ids[j])) not in broken]
    pairs = pairs[keep]
    n = len(x0)
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, labels = connected_components(g, directed=False)
    fixed_labels = set(labels[d["fixed"] == 1])
    block = np.isin(labels, list(fixed_labels))
    return labels, block


def geometry(run_dir, rup):
    d = state(run_dir)
    R = float(d["radius"].max())
    a = 2 * R
    labels, block = components(d, rup)
    x0, x1 = d["x0"], d["x"]
    lo = x0.min(axis=0) - R
    col0 = np.floor((x0[:, :2] - lo[:2]) / a).astype(int)
    col1 = np.floor((x1[:, :2] - lo[:2]) / a).astype(int)
    nx, ny = col0.max(axis=0) + 1
    h0 = np.full((nx, ny), np.nan)
    h1 = np.full((nx, ny), -np.inf)
    for (i, j), z in zip(col0, x0[:, 2] + R):
        h0[i, j] = z if np.isnan(h0[i, j]) else max(h0[i, j], z)
    z_s = float(np.nanmax(h0))
    inside = (col1[:, 0] >= 0) & (col1[:, 0] < nx) & (col1[:, 1] >= 0) & (col1[:, 1] < ny)
    # what fills a column: the block, and loose rubble still below the original top
    fill = (block | (x1[:, 2] + R <= z_s)) & inside
    for (i, j), z in zip(col1[fill], x1[fill, 2] + R):
        h1[i, j] = max(h1[i, j], z)
    hb = np.full((nx, ny), -np.inf)  # the block alone, for the lip
    for (i, j), z in zip(col1[block & inside], x1[block & inside, 2] + R):
        hb[i, j] = max(hb[i, j], z)
    bottom = float(x0[:, 2].min() - R)
    valid = ~np.isnan(h0)
    h1c = np.where(np.isinf(h1), bottom, h1)
    dig = np.where(valid, np.maximum(0.0, h0 - h1c), 0.0)
    raised = np.where(valid & ~np.isinf(hb), np.maximum(0.0, hb - z_s), 0.0)
    sizes = np.bincount(labels)
    frag = [int(sizes[l]) for l in np.unique(labels[~block]) if sizes[l] >= 2]
    free = int(sum(1 for l in np.unique(labels[~block]) if sizes[l] == 1))
    bottom_layer = block & (x0[:, 2] < x0[:, 2].min() + R)
    bulge = float(max(0.0, -d["displacement"][bottom_layer][:, 2].min())) if bottom_layer.any() \
        else 0.0
    body = d["body"]
    frag_z0 = [float(x0[labels == l, 2].mean()) for l in np.unique(labels[~block])
               if sizes[l] >= 2]
    return dict(
        crater_depth=float(dig.max()), crater_volume=float(dig.sum() * a * a),
        lip_height=float(raised.max()), lip_volume=float(raised.sum() * a * a),
        fragments=sorted(frag, reverse=True), free_particles=free,
        ejected=int(np.sum(~block & (x1[:, 2] - R > z_s))),
        fragments_from_back=sum(1 for z in frag_z0 if z < x0[:, 2].min() + 0.5 * (z_s - bottom)),
        back_bulge=float(bulge), perforated=bool(np.any(valid & np.isinf(h1))),
        thickness=z_s - bottom, surface=z_s, particle_volume=a ** 3,
        projectile_z=float(body["x"][0, 2]) if len(body["x"]) else None,
        projectile_r=float(body["radius"][0]) if len(body["x"]) else None)


def section_picture(ax, run_dir, rup, title, width_factor=1.0):
    """Cross-section through the impact axis (the lattice plane nearest y = centre), particles
    drawn to scale and coloured by their broken bonds; the projectile as an outline."""
    from matplotlib.collections import EllipseCollection
    from matplotlib.patches import Circle
    d = state(run_dir)
    R = float(d["radius"].max())
    ids = d["id"]
    nb = np.zeros(len(ids))
    if len(rup.get("id_a", [])):
        pos = {int(k): n for n, k in enumerate(ids)}
        for p in np.concatenate([rup["id_a"], rup["id_b"]]).astype(np.int64):
            if int(p) in pos:
                nb[pos[int(p)]] += 1
    yc = 0.5 * (d["x0"][:, 1].min() + d["x0"][:, 1].max())
    ys = np.unique(np.round(d["x0"][:, 1] / R) * R)
    y_plane = ys[np.argmin(np.abs(ys - yc))]
    sel = np.abs(d["x0"][:, 1] - y_plane) < 0.5 * R
    xs = d["x"][sel][:, [0, 2]] * 1e9
    ec = EllipseCollection(2 * R * 1e9 * np.ones(sel.sum()), 2 * R * 1e9 * np.ones(sel.sum()),
                           np.zeros(sel.sum()), units="xy", offsets=xs,
                           offset_transform=ax.transData, cmap="inferno_r", edgecolors="0.6",
                           linewidths=0.2)
    ec.set_array(nb[sel])
    ec.set_clim(0, 12)
    ax.add_collection(ec)
    b = d["body"]
    if len(b["x"]):
        ax.add_patch(Circle((b["x"][0, 0] * 1e9, b["x"][0, 2] * 1e9), b["radius"][0] * 1e9,
                            fill=False, color="tab:blue", lw=1.0))
    top = (d["x0"][:, 2].max() + R) * 1e9
    ax.axhline(top, color="tab:green", lw=0.6, ls="--")
    x_lo, x_hi = (d["x0"][:, 0].min() - R) * 1e9, (d["x0"][:, 0].max() + R) * 1e9
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim((d["x0"][:, 2].min() - 2 * R) * 1e9, top + 600)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=8)
    ax.tick_params(labelsize=6)
    return ec
