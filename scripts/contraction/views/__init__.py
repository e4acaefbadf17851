"""Pictures of a run (ParaView)."""

#: the pictures `contraction render` draws (views/pictures.py)
VIEWS = ("flow", "wall", "erosion")
