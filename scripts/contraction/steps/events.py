"""Selections from the DEM event tables (DEM/post/impacts.csv, docs/event-tables.md) that several outputs share."""

from __future__ import annotations

import pandas as pd


def first_contact_rows(impacts: pd.DataFrame, wall: str = "reducingWall") -> pd.DataFrame:
    """The first contact of each particle with ``wall``: its row of the impact table, by particle id."""
    on = impacts[impacts["wall"] == wall]
    return on.sort_values(["id", "t_on"], kind="stable").drop_duplicates("id", keep="first").reset_index(drop=True)
