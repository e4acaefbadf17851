"""couplingFoam's own outputs in CFD/postProcessing/coupling/, read by column name (their header lines name the
columns: coupling/src/cfdemCloud/cfdemCloud/cfdemCloud.C writes them).

    couplingDiagnostics.dat   one row per coupling step: time nTotal nLocated nOutside alphaMin dragX..Z
                              sourceX..Z balanceRelErr ... alphaAtParticles
    timing.dat                the run's wall-time split: tCFD_s, tDEM_s, tExchange_s (one "name value" a line)
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

DIAGNOSTICS = Path("postProcessing") / "coupling" / "couplingDiagnostics.dat"
TIMING = Path("postProcessing") / "coupling" / "timing.dat"


def read_diagnostics(cfd_or_file: str | Path) -> pd.DataFrame:
    """couplingDiagnostics.dat of a CFD case (or the file itself) as a table with its named columns."""
    path = Path(cfd_or_file)
    path = path / DIAGNOSTICS if path.is_dir() else path
    with path.open() as fh:
        header = fh.readline()
    if not header.startswith("#"):
        raise ValueError(f"{path}: no header line naming the columns")
    return pd.read_csv(path, sep=r"\s+", comment="#", names=header[1:].split(), header=None)


def read_timing(cfd: str | Path) -> dict[str, float]:
    """timing.dat of a CFD case: {tCFD_s, tDEM_s, tExchange_s} (s)."""
    table = pd.read_csv(Path(cfd) / TIMING, sep=r"\s+", header=None, names=["name", "seconds"])
    return dict(zip(table["name"], table["seconds"].astype(float)))
