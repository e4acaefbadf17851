"""How much the pressure-gradient force of a point particle misses of its finite size, where it strikes the wall.

couplingFoam's `pressureGradient` force is -rho_f V grad p read at the particle's centre. The force of the
undisturbed pressure on a sphere of radius a is -rho_f V <grad p>_a, the gradient averaged over its volume, which
by the divergence theorem is the surface integral (3 / (4 pi r^3)) oint p n dS at r = a. For a smooth field
<grad p>_r = grad p + (r^2 / 10) lap(grad p) + O(r^4) (Faxen's correction of the pressure force), so two radii
give the finite-size part at r = a without the gradient at the centre:

    finite-size part = a^2 / 10 lap(grad p) = (<grad p>_outer - <grad p>_inner) a^2 / (r_outer^2 - r_inner^2).

The check reads a finished member's flow (its `flow/` case, the latest time) with OpenFOAM's own cellPoint
sampling: p on two spheres around the centre of each particle's first contact with the reducing wall (L >= 0;
0.95 a, inside the liquid at contact, and 0.5 a) and grad(p) (fvc::grad, the force model's field, interpolated to
the centre). The sphere quadrature is exact for polynomials of degree below 24; the sampled p is piecewise linear
(cellPoint), so the averages carry the mesh's resolution. It reports, per contact, the finite-size part (its size,
and its component along grad p) and the resolution: the difference between grad p at the centre extrapolated from
the two spheres (the same expansion) and the interpolated grad(p) field there, two discretisations of one
gradient; all relative to the gradient. a is the member's particle radius (run.json particles.d / 2).

    python -m contraction.validation.finite_size runs/<study>/<member> [...] --out finite-size.csv
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from ..steps.coupled import latest_time
from ..steps.foamrun import run_foam

OUTER, INNER = 0.95, 0.5      # the two spheres' radii (particle radii)
POLAR = 12                    # Gauss-Legendre points in polar angle (x 24 in azimuth: 288 on each sphere)


def sphere_quadrature(polar: int = POLAR) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors and their surface weights (summing to 4 pi): Gauss-Legendre in cos(polar angle) times 2 polar
    equal steps in azimuth, exact for polynomials over the sphere of degree below 2 * polar."""
    mu, w = np.polynomial.legendre.leggauss(polar)
    azimuth = (np.arange(2 * polar) + 0.5) * np.pi / polar
    mu_g, az_g = np.meshgrid(mu, azimuth, indexing="ij")
    sin = np.sqrt(1.0 - mu_g**2)
    directions = np.column_stack([(sin * np.cos(az_g)).ravel(), (sin * np.sin(az_g)).ravel(), mu_g.ravel()])
    weights = np.repeat(w, 2 * polar) * np.pi / polar
    return directions, weights


def surface_average_gradient(p: np.ndarray, directions: np.ndarray, weights: np.ndarray,
                             radius: float) -> np.ndarray:
    """<grad p> over the ball of `radius`: (3 / (4 pi r^3)) oint p n dS, p sampled at centre + radius * n."""
    p = np.asarray(p, dtype=float)
    return 3.0 / (4.0 * np.pi * radius) * ((weights * p)[..., None] * directions).sum(axis=-2)


def finite_size_part(outer: np.ndarray, inner: np.ndarray, a: float, r_outer: float, r_inner: float) -> np.ndarray:
    """a^2 / 10 lap(grad p) from the averages over two balls (Faxen: <grad p>_r = grad p + r^2 / 10 lap grad p)."""
    return (np.asarray(outer) - np.asarray(inner)) * a**2 / (r_outer**2 - r_inner**2)


def sample_flow(flow: Path, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """p and grad(p) at `points` (cellPoint), from a copy of the flow case (the member's own is not touched).
    Points outside the mesh come back as NaN. The sampler writes each found point's input index as its distance
    (cloud set, axis distance), by which the values are put back in order."""
    time = latest_time(flow).name
    if float(time) <= 0:
        raise FileNotFoundError(f"{flow}: no solved time directory")
    with tempfile.TemporaryDirectory(prefix="finite-size-") as tmp:
        case = Path(tmp) / "case"
        for part in ("constant", "system"):
            shutil.copytree(flow / part, case / part)
        (case / time).mkdir()
        shutil.copy2(flow / time / "p", case / time / "p")
        run_foam("postProcess", case, ["-func", "grad(p)", "-latestTime"], log_name="postProcess.gradp")
        listed = "\n".join("(%.12g %.12g %.12g)" % tuple(q) for q in points)
        (case / "system" / "sampleSpheres").write_text(
            "FoamFile { version 2.0; format ascii; class dictionary; object sampleSpheres; }\n"
            "functions { spheres { type sets; libs (\"libsampling.so\"); interpolationScheme cellPoint;\n"
            "setFormat raw; fields (p grad(p));\n"
            f"sets ( points {{ type cloud; axis distance; points (\n{listed}\n); }} ); }} }}\n")
        run_foam("postProcess", case, ["-dict", "system/sampleSpheres", "-fields", "(p grad(p))", "-latestTime"],
                 log_name="postProcess.sample")
        out = case / "postProcessing" / "spheres" / time
        p = _by_index(np.loadtxt(out / "points_p.xy", ndmin=2), len(points), 1)[:, 0]
        grad = _by_index(np.loadtxt(out / "points_grad(p).xy", ndmin=2), len(points), 3)
    return p, grad


def _by_index(table: np.ndarray, count: int, columns: int) -> np.ndarray:
    """The sampled values in the order of the input points: the first column is each found point's index."""
    values = np.full((count, columns), np.nan)
    index = np.rint(table[:, 0]).astype(int)
    if len(table) and (index.min() < 0 or index.max() >= count or len(set(index)) != len(index)):
        raise RuntimeError("the sampler's point indices do not match the points sent")
    values[index] = table[:, 1:1 + columns]
    return values


def member_contacts(member: Path) -> pd.DataFrame:
    """Each particle's first contact with the reducing wall (L >= 0), from the member's analysis (centre, L,
    normal speed)."""
    impacts = pd.read_csv(member / "analysis" / "impacts.csv")
    first = impacts[impacts["first_contact"].astype(bool) & (impacts["L_mm"] >= 0)]
    return first[["id", "x", "y", "z", "L_mm", "vn_in"]].reset_index(drop=True)


def particle_radius(member: Path) -> float:
    """The member's particle radius (run.json particles.d / 2)."""
    return 0.5 * float(json.loads((member / "run.json").read_text())["particles"]["d"])


COLUMNS = ("id", "L_mm", "vn_in", "grad_p", "finite_size", "finite_size_along", "resolution")


def finite_size_table(member: Path, radius: float | None = None) -> pd.DataFrame:
    """Per first contact: |grad p| at the centre, the finite-size part and the resolution measure, both relative."""
    contacts = member_contacts(member)
    radius = particle_radius(member) if radius is None else radius
    n, w = sphere_quadrature()
    count = len(n)
    centres = contacts[["x", "y", "z"]].to_numpy()
    blocks = [np.vstack([c, c + OUTER * radius * n, c + INNER * radius * n]) for c in centres]
    points = np.vstack(blocks) if blocks else np.empty((0, 3))
    p, grad = sample_flow(member / "flow", points) if len(points) else (np.empty(0), np.empty((0, 3)))
    stride = 1 + 2 * count
    rows = []
    for i in range(len(contacts)):
        block_p = p[i * stride:(i + 1) * stride]
        centre_grad = grad[i * stride]
        outer = surface_average_gradient(block_p[1:1 + count], n, w, OUTER * radius)
        inner = surface_average_gradient(block_p[1 + count:], n, w, INNER * radius)
        size = np.linalg.norm(centre_grad)
        part = finite_size_part(outer, inner, radius, OUTER * radius, INNER * radius)
        centre_from_spheres = (OUTER**2 * inner - INNER**2 * outer) / (OUTER**2 - INNER**2)
        rows.append({"id": contacts.at[i, "id"], "L_mm": contacts.at[i, "L_mm"],
                     "vn_in": abs(contacts.at[i, "vn_in"]), "grad_p": size,
                     "finite_size": np.linalg.norm(part) / size,
                     # its component along grad p: > 0 where the volume's force is the stronger
                     "finite_size_along": float(part @ centre_grad) / size**2,
                     "resolution": np.linalg.norm(centre_from_spheres - centre_grad) / size})
    return pd.DataFrame(rows, columns=list(COLUMNS))


def summary(table: pd.DataFrame) -> pd.DataFrame:
    """Median and 90th percentile per range of L (the distance from the inner edge); contacts whose spheres
    left the liquid (NaN) are counted apart."""
    bins = pd.cut(table["L_mm"], [0.0, 0.5, 1.0, np.inf], right=False, labels=["0-0.5", "0.5-1", ">1"])
    grouped = table.assign(L_range=bins).groupby("L_range", observed=True)
    return pd.DataFrame({
        "contacts": grouped.size(), "sampled": grouped["finite_size"].count(),
        "grad_p_median": grouped["grad_p"].median(),
        "finite_size_median": grouped["finite_size"].median(),
        "finite_size_p90": grouped["finite_size"].quantile(0.9),
        "along_median": grouped["finite_size_along"].median(),
        "resolution_median": grouped["resolution"].median()})


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m contraction.validation.finite_size",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("members", nargs="+", type=Path, help="finished member directories (with flow/, analysis/)")
    parser.add_argument("--radius", type=float, help="particle radius (m; default: the member's, run.json)")
    parser.add_argument("--out", type=Path, help="write the per-contact table to this CSV")
    args = parser.parse_args(argv)
    if args.radius is not None and args.radius <= 0:
        parser.error(f"--radius = {args.radius:g} must be > 0 (m)")
    for m in args.members:
        if not all((m / f).exists() for f in ("flow", "analysis/impacts.csv", "run.json")):
            parser.error(f"{m}: not a finished member (needs flow/, analysis/impacts.csv and run.json)")
    table = pd.concat([finite_size_table(m, args.radius).assign(member=m.name) for m in args.members],
                      ignore_index=True)
    if args.out:
        table.to_csv(args.out, index=False)
    if table.empty:
        print("no first contacts with the reducing wall in these members")
        return 0
    print(summary(table).to_string(float_format=lambda v: f"{v:.3g}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
