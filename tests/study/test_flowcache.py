"""Members of a study share their mesh and steady flow (flowcache.py): one entry per flow in <study>/flows/,
hard-linked into every member of that flow; the key follows the flow's parameters, not the seed."""

from __future__ import annotations

import json

import pytest

from contraction.config.caseconfig import load_case
from contraction.steps.flowcache import ENTRY_FILE, flow_key, take_flow

from .conftest import BAD, GOOD, read_json

pytestmark = [pytest.mark.openfoam]


def test_each_flow_is_computed_once_in_the_study_cache(tiny_study):
    flows = tiny_study.study_dir / "flows"
    entries = sorted(p for p in flows.iterdir() if p.is_dir())
    # the two members differ in their fluid: two flows
    assert len(entries) == 2, entries
    for member in (GOOD, BAD):
        run = read_json(tiny_study.study_dir / member / "run.json")
        assert run["flow_cache_entry"] in {str(e) for e in entries}
        assert run["release"]["seed"] == 1 and run["fluid"]["name"] in member
    good = tiny_study.study_dir / GOOD
    entry = json.loads((good / "run.json").read_text())["flow_cache_entry"]
    # the member's flow is the entry's: the same files (hard links); its DEM step rewrote the wall STLs (by
    # replacing them, so the entry's stay as they were), with the same content
    cached = tiny_study.study_dir / "flows" / entry.split("/")[-1]
    for rel in ("flow/constant/polyMesh/points", "flow/flow-summary.json"):
        assert (good / rel).stat().st_ino == (cached / rel).stat().st_ino, rel
    stl = "DEM/meshes/reducingWall.stl"
    assert (good / stl).read_text() == (cached / stl).read_text()


def test_a_member_of_a_cached_flow_takes_it_without_solving(tiny_study, tmp_path):
    good = tiny_study.study_dir / GOOD
    case = load_case(good / "member.toml", ["release.seed=7"])     # another seed: the same flow
    root = tiny_study.study_dir / "flows"
    before = {p.name: p.stat().st_mtime_ns for p in root.iterdir()}
    said: list[str] = []
    member = tmp_path / "u2.5-crosslinked-s7"
    summary = take_flow(case, member, root, echo=said.append)
    assert said and said[0].startswith("flow cache: reusing"), said
    assert {p.name: p.stat().st_mtime_ns for p in root.iterdir()} == before, "the cache was rewritten"
    assert summary == read_json(good / "flow" / "flow-summary.json")
    assert read_json(member / "run.json")["dem"]["release"]["seed"] == 7
    assert (member / "flow" / "constant" / "polyMesh" / "owner").is_file()
    assert (member / "DEM" / "meshes" / "upstreamWall.stl").is_file()


def test_the_key_follows_the_flow_not_the_seed(tiny_study):
    member = tiny_study.study_dir / GOOD / "member.toml"
    key = flow_key(load_case(member))
    assert flow_key(load_case(member, ["release.seed=99", "dem.end_time=0.5"])) == key
    for change in ("flow.inlet_velocity=3.5", "fluid.name='base'", "mesh.preset='medium'", "run.np=2",
                   "geometry.L2=0.3", "stl.n_theta=36"):
        assert flow_key(load_case(member, [change])) != key, change
    entry = tiny_study.study_dir / "flows" / key
    assert read_json(entry / ENTRY_FILE)["key"] == key
