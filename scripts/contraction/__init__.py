"""The contraction toolkit: case files, case generation, the member steps, pictures, studies (README: Layout)."""

from pathlib import Path

#: the repository the package runs from: its templates (foam-templates/, liggghts-input/, paraview/,
#: study-templates/) and the coupling build
ROOT = Path(__file__).resolve().parents[2]
