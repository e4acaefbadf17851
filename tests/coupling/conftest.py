"""Coupled tests need the couplingFoam solver that `make setup` builds from coupling/."""

from __future__ import annotations

import pytest

from contraction.steps.foamrun import COUPLING_PLATFORM


@pytest.fixture(autouse=True)
def _coupling_built():
    for exe in ("couplingFoam",):
        if not (COUPLING_PLATFORM / "bin" / exe).is_file():
            pytest.fail(f"{exe} not built in {COUPLING_PLATFORM / 'bin'}: run `make setup`")
