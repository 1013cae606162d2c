"""The paper's field figures (Lee & Huang, Figs. 4 and 5) for one run:
the contours c = 0.1 and 0.5 over a colour map (p_d by default), the
experiment's free surface as symbols, axes in cm. The fields are read by
ParaView's OpenFOAM reader (the `<case>.foam` that `collapse generate`
writes) and drawn by matplotlib offscreen. `collapse figures` runs this with
pvpython; it can be run by hand the same way:

    pvpython collapse_figures.py --foam RUN/case.foam --out DIR --times 0.66 1.32 \
        [--color p_d|c|us|slip] [--experiment 0.66=surface.csv ...] [--decomposed] [--animate]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import CellCenters, MergeBlocks, OpenFOAMReader  # noqa: E402
from vtk.numpy_interface import dataset_adapter as dsa  # noqa: E402

COLOURS = {  # name: (label, colour map, symmetric about 0)
    "p_d": ("p$_d$ [Pa]", "RdBu_r", True),
    "c": ("c [-]", "viridis", False),
    "us": ("|u$_s$| [cm/s]", "magma", False),
    "slip": ("|u$_f$ - u$_s$| [cm/s]", "magma", False),
}


def arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--foam", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--times", type=float, nargs="+", default=[])
    p.add_argument("--animate", action="store_true", help="every written time as frame_NNNN.png, fixed scales")
    p.add_argument("--color", choices=sorted(COLOURS), default="p_d")
    p.add_argument("--experiment", nargs="*", default=[], help="TIME=CSV of x, h [m] of the measured surface")
    p.add_argument("--title", default="")
    p.add_argument("--decomposed", action="store_true", help="read processor*/ (a parallel run not reconstructed)")
    return p.parse_args()


def measured_surfaces(pairs):
    surfaces = {}
    for pair in pairs:
        t, path = pair.split("=", 1)
        surfaces[float(t)] = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return surfaces


def fields_at(centres, t):
    centres.UpdatePipeline(t)
    data = dsa.WrapDataObject(servermanager.Fetch(centres))
    xy = np.asarray(data.Points)[:, :2]
    us, uf = np.asarray(data.PointData["Us"]), np.asarray(data.PointData["Uf"])
    return xy, {
        "c": np.asarray(data.PointData["c"]),
        "p_d": np.asarray(data.PointData["p_rgh"]),
        "us": 100 * np.linalg.norm(us, axis=1),
        "slip": 100 * np.linalg.norm(uf - us, axis=1),
    }


def grid_of(xy, values):
    """Cell centres of the structured mesh as 2-D arrays (x along columns)."""
    xs, ys = np.unique(np.round(xy[:, 0], 9)), np.unique(np.round(xy[:, 1], 9))
    ix = np.searchsorted(xs, np.round(xy[:, 0], 9))
    iy = np.searchsorted(ys, np.round(xy[:, 1], 9))
    grid = {k: np.full((ys.size, xs.size), np.nan) for k in values}
    for k, v in values.items():
        grid[k][iy, ix] = v
    return xs, ys, grid


def colour_range(field, symmetric):
    lo, hi = np.nanpercentile(field, 1), np.nanpercentile(field, 99)
    if symmetric:
        lo, hi = -max(abs(lo), abs(hi), 1e-12), max(abs(lo), abs(hi), 1e-12)
    return lo, hi


def height_shown(ys, c):
    """Where the grains are, with room above them [cm]."""
    return min(max(100 * ys[np.any(c > 0.1, axis=1)].max(initial=0) * 1.8, 3), 100 * ys[-1])


def draw(t, xs, ys, grid, colour, surface, args, path, fixed=None):
    """One figure; `fixed` = (lo, hi, top) holds the scales of an animation's frames."""
    label, cmap, symmetric = COLOURS[colour]
    field = grid[colour]
    fig, ax = plt.subplots(figsize=(10, 3.6), constrained_layout=True)
    lo, hi = fixed[:2] if fixed else colour_range(field, symmetric)
    image = ax.pcolormesh(100 * xs, 100 * ys, field, cmap=cmap, vmin=lo, vmax=hi, shading="nearest")
    fig.colorbar(image, ax=ax, label=label, pad=0.01)
    contours = ax.contour(100 * xs, 100 * ys, grid["c"], levels=[0.1, 0.5], colors=["0.35", "k"],
                          linewidths=[1.0, 1.6])
    ax.clabel(contours, fmt={0.1: "c = 0.1", 0.5: "c = 0.5"}, fontsize=8)
    if surface is not None:
        ax.plot(100 * surface[:, 0], 100 * surface[:, 1], "o", mfc="none", mec="tab:green", ms=4,
                label="experiment (Rondon et al. 2011)")
        ax.legend(loc="upper right", fontsize=8)
    ax.set_ylim(0, fixed[2] if fixed else height_shown(ys, grid["c"]))
    ax.set_aspect("equal")
    ax.set_xlabel("x [cm]")
    ax.set_ylabel("y [cm]")
    ax.set_title(f"{args.title} t = {t:g} s".strip())
    # Through <path>.tmp and a rename, as every file the tools write: a
    # reader never finds half a figure, and a failed write leaves the old one
    try:
        fig.savefig(path + ".tmp", dpi=150, format="png")
        os.replace(path + ".tmp", path)
    except OSError as e:
        if os.path.exists(path + ".tmp"):
            os.remove(path + ".tmp")
        raise SystemExit(f"{path}: could not write the figure: {e.strerror}")
    finally:
        plt.close(fig)
    print(f"{t:.17g} {path}")  # what the caller reads back: each figure and the time it shows


def animate(centres, written, args):
    """Every written time as frame_NNNN.png, on one colour scale and one height."""
    frames = []
    for t in written:
        xy, values = fields_at(centres, float(t))
        frames.append((float(t),) + grid_of(xy, values))
    symmetric = COLOURS[args.color][2]
    ranges = np.array([colour_range(g[args.color], symmetric) for _, _, _, g in frames])
    top = max(height_shown(ys, g["c"]) for _, _, ys, g in frames)
    fixed = (ranges[:, 0].min(), ranges[:, 1].max(), top)
    for i, (t, xs, ys, grid) in enumerate(frames):
        draw(t, xs, ys, grid, args.color, None, args, os.path.join(args.out, f"frame_{i:04d}.png"), fixed)


def main():
    args = arguments()
    os.makedirs(args.out, exist_ok=True)
    reader = OpenFOAMReader(FileName=args.foam)
    reader.MeshRegions = ["internalMesh"]
    if args.decomposed:
        reader.CaseType = "Decomposed Case"
        reader.UpdatePipelineInformation()  # the times of processor*/
    reader.CellArrays = ["c", "p_rgh", "Us", "Uf"]
    written = np.asarray(reader.TimestepValues, dtype=float)
    if written.size == 0:
        raise SystemExit(f"{args.foam}: no written time to draw")
    centres = CellCenters(Input=MergeBlocks(Input=reader))
    surfaces = measured_surfaces(args.experiment)
    if args.animate:
        animate(centres, written, args)
        return
    drawn = set()
    for wanted in args.times:
        t = float(written[np.argmin(np.abs(written - wanted))])  # the written time nearest
        if t in drawn:
            continue
        drawn.add(t)
        xy, values = fields_at(centres, t)
        xs, ys, grid = grid_of(xy, values)
        # The measured surface only where the run has a time written close to it
        surface = surfaces.get(wanted) if abs(t - wanted) <= 0.05 * max(wanted, 0.1) else None
        draw(t, xs, ys, grid, args.color, surface, args, os.path.join(args.out, f"field_{args.color}_t{t:g}.png"))


main()
