"""Reads a run's results.h5 with h5py, as a user would, and checks that
every group, dataset and attribute of docs/hdf5-schema.md is where the
schema says, with its units. Usage: hdf5_schema_check.py RESULTS.h5"""
import sys

import h5py
import numpy as np

ROOT_STRINGS = ("solver", "openfoam_build", "git_revision", "run_status")
ROOT_NUMBERS = ("wall_seconds", "time_steps", "cells")
DIAGNOSTIC_UNITS = {"time": "s", "H(c=0.5)": "m", "L(c=0.5)": "m", "H(c=0.1)": "m", "L(c=0.1)": "m",
                    "c_max": "1", "pd_max": "Pa", "pd_min": "Pa", "solid_mass": "kg/m"}


def fail(what):
    sys.exit(f"{sys.argv[1]}: {what}")


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def check_root(f):
    for name in ROOT_STRINGS:
        if not isinstance(f.attrs.get(name), (str, bytes)) or not text(f.attrs[name]):
            fail(f"root attribute {name} missing or not a string")
    for name in ROOT_NUMBERS:
        if not np.issubdtype(np.asarray(f.attrs.get(name, "")).dtype, np.number):
            fail(f"root attribute {name} missing or not a number")
    if text(f.attrs["solver"]) != "granularTwoPhaseFoam" or text(f.attrs["run_status"]) != "done":
        fail("solver or run_status not as the schema says")
    if f.attrs["cells"] <= 0 or f.attrs["time_steps"] <= 0:
        fail("cells or time_steps not positive")


def check_parameters(f):
    p = f["parameters"].attrs
    if float(p["model.K"]) <= 0 or float(p["mesh.cell_size"]) <= 0 or not 0 < float(p["geometry.c_i"]) < 1:
        fail("parameters model.K, mesh.cell_size or geometry.c_i missing or out of range")
    if text(p["tau_p.model"]) not in ("rz", "engelund", "new", "c1"):
        fail(f"parameters tau_p.model is {p['tau_p.model']!r}")


def check_diagnostics(f):
    d = f["diagnostics"]
    n = d["time"].shape
    expected = dict(DIAGNOSTIC_UNITS)
    for name in d:
        if name.startswith("pd_bed(x="):
            expected[name] = "Pa"
        elif name.startswith("solid_beyond(x="):
            expected[name] = "1"
    for name, unit in expected.items():
        if name not in d:
            fail(f"diagnostics/{name} missing")
        if d[name].ndim != 1 or d[name].shape != n:
            fail(f"diagnostics/{name} has shape {d[name].shape}, time {n}")
        if text(d[name].attrs.get("units", "")) != unit:
            fail(f"diagnostics/{name} units {d[name].attrs.get('units')!r}, schema {unit!r}")
    if not np.all(np.diff(d["time"][:]) > 0):
        fail("diagnostics/time not increasing")


def check_profiles(f):
    for level in ("c0.5", "c0.1"):
        g = f["profiles"][level]
        m, k = g["time"].shape[0], g["x"].shape[0]
        if g["h"].shape != (m, k) or m == 0 or k == 0:
            fail(f"profiles/{level}/h has shape {g['h'].shape}, schema [{m}][{k}]")
        for name, unit in (("time", "s"), ("x", "m"), ("h", "m")):
            if text(g[name].attrs.get("units", "")) != unit:
                fail(f"profiles/{level}/{name} units {g[name].attrs.get('units')!r}, schema {unit!r}")
        if np.min(g["h"][:]) < 0:
            fail(f"profiles/{level}/h negative")


with h5py.File(sys.argv[1], "r") as results:
    check_root(results)
    check_parameters(results)
    check_diagnostics(results)
    check_profiles(results)
print(f"{sys.argv[1]}: as docs/hdf5-schema.md says")
