"""The wet-contact tests run the real demDriver, as the DEM tests do."""

from ..dem.conftest import dem_driver  # noqa: F401  (the session fixture)
