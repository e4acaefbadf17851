"""The report's mesh-convergence section: it names the level that is the study's own mesh, shows the levels
and the acceptance checks, and says so when there is no convergence study."""

from __future__ import annotations

from pathlib import Path

from contraction.config.caseconfig import parse_case
from contraction.studies.report import MemberInfo, convergence_section
from contraction.studies.study import Member


def _summary(**mesh: object) -> dict:
    return parse_case({"mesh": {"preset": "coarse", **mesh}, "flow": {"inlet_velocity": 2.5}}).mesh.summary()


MESH = _summary()


def _info(mesh: dict) -> MemberInfo:
    return MemberInfo(Member("u2.5-crosslinked-s1", 2.5, "crosslinked", 1), Path("m"), "finished",
                      run={"mesh": mesh})


def _level(k: int, mesh: dict) -> dict:
    return {"level": k, "mesh": mesh, "wall_cell_d": mesh["wall_cell"], "cells": mesh["cells"], "n_touching": 50,
            "speed": 5.0, "vn": 1.1, "vt": 5.0, "angle_deg": 11.7, "crater_max_um": 17.0, "depth_peak_um": 4.0}


def test_the_study_mesh_is_located_among_the_levels():
    coarser = _summary(wall_cell=0.2, edge_cell=0.35, wall_growth=1.15)
    conv = {"name": "demo", "seeds": 3, "ratio": 1.5, "levels": [_level(0, coarser), _level(1, MESH)],
            "acceptance": {"case_mesh_vt": {"difference": 0.018, "tolerance": 0.05, "within": True}},
            "gci": [{"quantity": "vt", "order": 1.28, "phi_ext": 5.37, "gci_fine21": 0.033}]}
    text = "\n".join(convergence_section(conv, [_info(MESH)]))
    assert "this study's mesh is level L1 of the convergence study" in text
    assert "| 1 | 0.1333 | 100,900 |" in text and "| case_mesh_vt | 0.018 | 0.05 | yes |" in text
    other = "\n".join(convergence_section(conv, [_info(_summary(n_theta=12))]))
    assert "none of the convergence study's levels" in other


def test_no_convergence_study_is_said():
    text = "\n".join(convergence_section(None, [_info(MESH)]))
    assert "No mesh-convergence study" in text and "0.1333 d" in text
