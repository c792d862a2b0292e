#!/usr/bin/env python3
"""The magnets' speeds as the thesis's video measured them (sec. 4.3.5, Tables 4.1-4.4).

The experiment filmed the bottle from the side at 500 frames per second and measured 5-6
magnets: a translational speed as the distance moved over 2-4 frames, a rotational one as the
fraction of a turn over 2-3 frames, of magnets visible through the glass (Fig. 4.17: "the magnet
nearest to the right wall"). The DEM's mean speeds are instantaneous means over all magnets.
This script applies the video's measurement to the trajectory of each dem.device node that
wrote one (trajectory_every: 2 ms, as in workflows/dem_c_coil.yaml), so the two can be compared
like with like, and prints the experiment's means with their standard errors.

Usage: scripts/dem_video_speeds.py OUT [--from 0.2] [--wall-gap 0.5e-3]
OUT is the output folder of maic run; every OUT/<node>.trajectory.h5 is read.
"""
import argparse
import glob
import os
import sys

import h5py
import numpy as np

# Thesis Tables 4.1-4.4 (6 and 5 magnets): rotational [rad/s], translational [cm/s]
EXPERIMENT = {
    "vertical": ([1178, 785, 392, 588, 392, 785], [53, 42, 44, 18, 84, 43]),
    "horizontal": ([392, 785, 785, 392, 392], [53, 67, 53, 67, 50]),
}
FRAME = 2e-3  # s, 500 frames per second


def mean_se(values):
    v = np.asarray(values, dtype=float)
    return v.mean(), v.std(ddof=1) / np.sqrt(len(v))


def read_frames(path):
    with h5py.File(path, "r") as f:
        frames = f["frames"]
        keys = sorted(frames.keys())
        x = np.array([frames[k]["position"][:] for k in keys])
        v = np.array([frames[k]["velocity"][:] for k in keys])
        w = np.array([frames[k]["angular_velocity"][:] for k in keys])
        radius = None
        if "radius" in f:
            radius = np.array(f["radius"][:])
    return x, v, w, radius


def frame_interval(path):
    with h5py.File(path, "r") as f:
        t = [f["frames"][k].attrs.get("time") for k in sorted(f["frames"].keys())[:2]]
    if t[0] is None or t[1] is None:
        return None
    return float(t[1] - t[0])


def measure(path, t_from, wall_gap, radius_default):
    x, v, w, radius = read_frames(path)
    dt = frame_interval(path) or FRAME
    if abs(dt - FRAME) > 1e-9:
        sys.exit(f"{path}: frames every {dt} s; the video's measurement needs 2 ms "
                 "(trajectory_every: 2 ms)")
    r = radius if radius is not None else np.full(x.shape[1], radius_default)
    first = int(round(t_from / dt))
    if first >= len(x) - 4:
        sys.exit(f"{path}: fewer than 5 frames after t = {t_from} s")
    x, v, w = x[first:], v[first:], w[first:]
    # the camera looks through the box's y = 0 wall (dem.device's box spans [0, L] on each
    # axis): a magnet is visible when its surface is within wall_gap of that wall
    visible = x[:, :, 1] - r[None, :] < wall_gap
    row = {"all |v|": np.linalg.norm(v, axis=2).mean() * 100,
           "all |w|": np.linalg.norm(w, axis=2).mean()}
    for k in (2, 3, 4):
        chord = np.linalg.norm(x[k:] - x[:-k], axis=2) / (k * dt) * 100
        row[f"chord {k}"] = chord.mean()
        row[f"wall chord {k}"] = chord[visible[:-k]].mean()
    row["wall |w|"] = np.linalg.norm(w, axis=2)[visible].mean()
    row["wall |w_y|"] = np.abs(w[:, :, 1])[visible].mean()
    row["wall fraction"] = visible.mean()
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", help="output folder of maic run")
    ap.add_argument("--from", dest="t_from", type=float, default=0.2,
                    help="start of the averaging window, s after the first frame (default 0.2)")
    ap.add_argument("--wall-gap", type=float, default=0.5e-3,
                    help="a magnet within this gap [m] of the camera's wall is visible")
    ap.add_argument("--radius", type=float, default=1.18e-3,
                    help="magnet radius [m] if the trajectory does not store it")
    a = ap.parse_args()
    paths = sorted(glob.glob(os.path.join(a.out, "*.trajectory.h5")))
    if not paths:
        sys.exit(f"{a.out}: no <node>.trajectory.h5 (run the nodes with trajectory_every: 2 ms)")
    print("experiment (thesis Tables 4.1-4.4): mean +- standard error of the mean")
    for name, (rot, tr) in EXPERIMENT.items():
        (mr, sr), (mt, st) = mean_se(rot), mean_se(tr)
        print(f"  {name:10s} rotational {mr:5.0f} +- {sr:3.0f} rad/s ({sr / mr:4.0%}), "
              f"translational {mt:4.1f} +- {st:3.1f} cm/s ({st / mt:4.0%})")
    cols = ["all |v|", "chord 2", "chord 4", "wall chord 2", "wall chord 4", "all |w|",
            "wall |w|", "wall |w_y|", "wall fraction"]
    print(f"from t = {a.t_from} s; translational in cm/s, rotational in rad/s; 'wall': magnets "
          f"within {a.wall_gap * 1e3:g} mm of the camera's wall")
    print(f"  {'node':28s}" + "".join(f"{c:>14s}" for c in cols))
    for p in paths:
        node = os.path.basename(p)[: -len(".trajectory.h5")]
        row = measure(p, a.t_from, a.wall_gap, a.radius)
        print(f"  {node:28s}" + "".join(
            f"{row[c]:14.2f}" if c == "wall fraction" else f"{row[c]:14.1f}" for c in cols))


if __name__ == "__main__":
    main()
