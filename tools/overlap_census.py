#!/usr/bin/env python3
"""How deep the fibers of a result file overlap, snapshot by snapshot.

usage: tools/overlap_census.py RESULT.h5 [--csv OUT.csv]

For every snapshot (`/snapshots/<k>`, every `output.snapshot_strain`) it measures the
overlap r_i + r_j - |closest points| of every pair of sphero-cylinder elements of different
fibers from their positions and orientations alone, independently of the contact code, and
prints per snapshot: the overlapping element pairs, how many overlap by more than 0.1, 0.2
and 0.3 d, the 99th percentile and the largest overlap over d, and where the deep pairs
(> 0.2 d) touch: at a joint (a closest point at an inner end of an element, on one or both
elements), at a free fiber end, or along the sides. The census counts element pairs: a
fiber pressed into another at a joint is two pairs, one per element of the joint.

The largest overlap agrees with `/timeseries/overlap_max` at the snapshot strains, which the
run's interpenetration monitor computes with the contact code's own geometry.
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fiberdem_python  # noqa: E402

fiberdem_python.ensure_modules()
import h5py  # noqa: E402
import numpy as np  # noqa: E402

THRESHOLDS = (0.1, 0.2, 0.3)  # overlap over d
DEEP = 0.2


def body_axis(q):
    """q e_z q* for unit quaternions (w, x, y, z), one per row."""
    w, x, y, z = q.T
    return np.stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)], axis=1)


def candidate_pairs(x, cutoff):
    """Pairs i < j whose centres are within `cutoff` of each other (cell list)."""
    lo = x.min(axis=0)
    cell = np.floor((x - lo) / cutoff).astype(np.int64) + 1  # a ring of empty cells around
    dims = cell.max(axis=0) + 2
    key = cell[:, 0] + dims[0] * (cell[:, 1] + dims[1] * cell[:, 2])
    order = np.argsort(key, kind="stable")
    sorted_key = key[order]
    out_i, out_j = [], []
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                nk = key + dx + dims[0] * (dy + dims[1] * dz)
                first = np.searchsorted(sorted_key, nk, side="left")
                count = np.searchsorted(sorted_key, nk, side="right") - first
                i = np.repeat(np.arange(len(x)), count)
                offset = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
                j = order[np.repeat(first, count) + offset]
                keep = i < j
                out_i.append(i[keep])
                out_j.append(j[keep])
    i, j = np.concatenate(out_i), np.concatenate(out_j)
    near = np.einsum("ij,ij->i", x[i] - x[j], x[i] - x[j]) <= cutoff * cutoff
    return i[near], j[near]


def closest_parameters(p1, d1, p2, d2):
    """Parameters s, t in [0, 1] of the closest points of segments p1 + s d1 and p2 + t d2
    (rows), and their distance. The least distance of five candidates: the clamped solution
    of the two lines, and each end of either segment with its nearest point on the other.
    The lines' solution loses its precision as the segments turn parallel (its determinant
    cancels), where the least distance is at an end: the candidates cover both."""
    r = p1 - p2
    a = np.einsum("ij,ij->i", d1, d1)
    e = np.einsum("ij,ij->i", d2, d2)
    b = np.einsum("ij,ij->i", d1, d2)
    c = np.einsum("ij,ij->i", d1, r)
    f = np.einsum("ij,ij->i", d2, r)
    den = a * e - b * b
    safe = np.where(den > 0, den, 1.0)
    s_lines = np.where(den > 0, np.clip((b * f - c * e) / safe, 0, 1), 0.0)
    t_lines = np.clip((b * s_lines + f) / e, 0, 1)
    best_s, best_t, best = None, None, None
    for s, t in ((s_lines, t_lines),
                 (np.zeros_like(a), None), (np.ones_like(a), None),
                 (None, np.zeros_like(a)), (None, np.ones_like(a))):
        if t is None:
            t = np.clip((b * s + f) / e, 0, 1)
        if s is None:
            s = np.clip((b * t - c) / a, 0, 1)
        gap = r + s[:, None] * d1 - t[:, None] * d2
        dist = np.sqrt(np.einsum("ij,ij->i", gap, gap))
        if best is None:
            best_s, best_t, best = s, t, dist
        else:
            closer = dist < best
            best_s = np.where(closer, s, best_s)
            best_t = np.where(closer, t, best_t)
            best = np.where(closer, dist, best)
    return best_s, best_t, best


def census(f):
    half = f["elements/half_length"][:]
    radius = f["elements/radius"][:]
    first = f["fibers/first_element"][:]
    fiber = np.repeat(np.arange(len(first) - 1), np.diff(first))
    starts = np.zeros(len(half), bool)
    starts[first[:-1]] = True
    ends = np.zeros(len(half), bool)
    ends[first[1:] - 1] = True
    d = 2.0 * radius.max()
    cutoff = 2.0 * (half.max() + radius.max())
    rows = []
    for k in sorted(f["snapshots"], key=int):
        g = f["snapshots"][k]
        x = g["positions"][:]
        axis = body_axis(g["orientations"][:])
        i, j = candidate_pairs(x, cutoff)
        other = fiber[i] != fiber[j]
        i, j = i[other], j[other]
        s, t, dist = closest_parameters(x[i] - half[i, None] * axis[i], 2 * half[i, None] * axis[i],
                                        x[j] - half[j, None] * axis[j], 2 * half[j, None] * axis[j])
        overlap = (radius[i] + radius[j] - dist) / d

        def where(e, u):  # closest point at an inner end (joint) or at a free fiber end
            at_start, at_end = u <= 1e-9, u >= 1 - 1e-9
            return ((at_start & ~starts[e]) | (at_end & ~ends[e]),
                    (at_start & starts[e]) | (at_end & ends[e]))

        joint_i, free_i = where(i, s)
        joint_j, free_j = where(j, t)
        deep = overlap > DEEP
        joints = (joint_i.astype(int) + joint_j.astype(int))[deep]
        free = (free_i | free_j)[deep]
        touching = overlap[overlap > 0]
        rows.append({
            "strain": float(g.attrs["strain"]),
            "pairs": int(touching.size),
            **{f"over_{h:g}d": int((overlap > h).sum()) for h in THRESHOLDS},
            "p99_over_d": float(np.percentile(touching, 99)) if touching.size else 0.0,
            "max_over_d": float(touching.max()) if touching.size else 0.0,
            "deep_joint_both": int((joints == 2).sum()),
            "deep_joint_one": int((joints == 1).sum()),
            "deep_free_end": int((free & (joints == 0)).sum()),
            "deep_sides": int((~free & (joints == 0)).sum()),
        })
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("result")
    p.add_argument("--csv", help="also write the table as CSV")
    a = p.parse_args()
    with h5py.File(a.result, "r") as f:
        if "snapshots" not in f or len(f["snapshots"]) == 0:
            sys.exit(f"{a.result}: no /snapshots to measure (output.snapshot_strain)")
        rows = census(f)
    keys = list(rows[0])
    print(" ".join(f"{k:>15}" for k in keys))
    for r in rows:
        print(" ".join(f"{r[k]:15.4g}" if isinstance(r[k], float) else f"{r[k]:15d}" for k in keys))
    if a.csv:
        with open(a.csv, "w", newline="") as out:
            w = csv.DictWriter(out, fieldnames=keys)
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
