"""`make setup` is idempotent, and its OpenFOAM dev prefix really builds an application against the Debian
libraries (wmake, lnInclude headers, the matching defines)."""

from __future__ import annotations

import subprocess
import textwrap
import time
from pathlib import Path


from contraction.config.caseconfig import load_case
from contraction.steps.flowcase import convert_mesh, flow_template_values
from contraction.casegen.mesh import build_contraction
from contraction.casegen.render import FOAM_TEMPLATES, render_tree
from contraction.steps.foamrun import foam_env
from tests.conftest import ROOT


def _tree_state(root: Path) -> dict[str, float]:
    return {str(p): p.stat().st_mtime for p in [*root.glob(".foam-dev/.prepared-*"), *root.glob(".venv/.installed-*"),
                                                 root / ".foam-dev" / "env.sh"]}


def test_second_setup_changes_nothing_and_is_fast():
    before = _tree_state(ROOT)
    assert any(".prepared-" in k for k in before) and any(".installed-" in k for k in before)
    t0 = time.perf_counter()
    proc = subprocess.run(["bash", "scripts/setup.sh"], cwd=ROOT, capture_output=True, text=True)
    elapsed = time.perf_counter() - t0
    assert proc.returncode == 0, proc.stderr
    assert "Debian packages present" in proc.stdout
    assert "OpenFOAM dev prefix ready" in proc.stdout
    assert "Python environment ready" in proc.stdout
    assert _tree_state(ROOT) == before
    assert elapsed < 60


def test_dev_prefix_builds_and_runs_an_openfoam_application(tmp_path):
    app = tmp_path / "countCells"
    (app / "Make").mkdir(parents=True)
    (app / "Make" / "files").write_text("countCells.C\n\nEXE = $(FOAM_USER_APPBIN)/countCells\n")
    (app / "Make" / "options").write_text("EXE_INC = -I$(LIB_SRC)/finiteVolume/lnInclude "
                                          "-I$(LIB_SRC)/meshTools/lnInclude\n"
                                          "EXE_LIBS = -lfiniteVolume -lmeshTools\n")
    (app / "countCells.C").write_text(textwrap.dedent("""\
        #include "fvCFD.H"
        int main(int argc, char *argv[])
        {
            #include "setRootCase.H"
            #include "createTime.H"
            #include "createMesh.H"
            Info<< "cells " << returnReduce(mesh.nCells(), sumOp<label>())
                << " volume " << gSum(mesh.V()) << endl;
            return 0;
        }
        """))
    env_sh = ROOT / ".foam-dev" / "env.sh"
    user_dir = tmp_path / "user"
    build = subprocess.run(["bash", "-c", f". {env_sh} && export FOAM_USER_APPBIN={user_dir} && "
                            f"mkdir -p {user_dir} && cd {app} && wmake"], capture_output=True, text=True)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    exe = user_dir / "countCells"
    assert exe.is_file()

    case = load_case(ROOT / "cases/contraction/case.toml")
    cfd = tmp_path / "CFD"
    render_tree([FOAM_TEMPLATES / "steadyFlow"], cfd, flow_template_values(case), skip={"0.RAS"})
    info = build_contraction(case.geometry, case.mesh, cfd / "mesh" / "c.msh")
    convert_mesh(cfd, cfd / "mesh" / "c.msh")
    run = subprocess.run([str(exe)], cwd=cfd, capture_output=True, text=True, env=foam_env())
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"cells {info['cells']} volume" in run.stdout
