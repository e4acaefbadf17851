"""A private single-node SLURM cluster (scripts/local-slurm) for the tests that submit for real: its own
slurm.conf through SLURM_CONF, nothing in /etc/slurm, its daemons stopped by pid at the end of the session."""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from ..conftest import ROOT

LOCAL_SLURM = ROOT / "scripts" / "local-slurm"
SBIN = "/usr/sbin:/sbin"


def _daemons(cluster: Path) -> list[str]:
    """The processes of this cluster still alive (pid files of munged, slurmctld, slurmd)."""
    left = []
    for pidfile in (cluster / "munge" / "munged.pid", cluster / "slurmctld.pid", cluster / "slurmd.pid"):
        try:
            pid = int(pidfile.read_text().split()[0])
        except (OSError, ValueError, IndexError):
            continue
        if Path(f"/proc/{pid}").exists():
            left.append(f"{pidfile.stem} (pid {pid})")
    return left


@pytest.fixture(scope="session")
def local_slurm() -> dict[str, str]:
    """The environment that submits to the private cluster (SLURM_CONF set)."""
    path = f"{os.environ['PATH']}:{SBIN}"
    missing = [exe for exe in ("sbatch", "squeue", "slurmctld", "slurmd", "munged")
               if shutil.which(exe, path=path) is None]
    if missing:
        pytest.fail(f"{', '.join(missing)} not installed: run `make setup`")
    # not below pytest's tmp folder: munged needs every folder on its socket's path to be reachable by all users
    cluster = Path(tempfile.mkdtemp(prefix="toolkit-slurm-"))
    cluster.chmod(0o755)
    r = subprocess.run([str(LOCAL_SLURM), "start", str(cluster)], capture_output=True, text=True, timeout=120,
                       stdin=subprocess.DEVNULL)
    if r.returncode != 0:
        subprocess.run([str(LOCAL_SLURM), "stop", str(cluster)], capture_output=True, timeout=120)
        shutil.rmtree(cluster, ignore_errors=True)
        pytest.skip(f"the private SLURM cluster could not start here: {r.stderr.strip()}")
    env = dict(os.environ, SLURM_CONF=str(cluster / "slurm.conf"))
    try:
        yield env
    finally:
        queue = subprocess.run(["squeue", "-h"], env=env, capture_output=True, text=True).stdout.strip()
        subprocess.run([str(LOCAL_SLURM), "stop", str(cluster)], capture_output=True, timeout=120)
        left = _daemons(cluster)
        shutil.rmtree(cluster, ignore_errors=True)
        assert not queue, f"jobs left in the queue at the end of the tests: {queue}"
        assert not left, f"SLURM or munge processes left: {', '.join(left)}"
