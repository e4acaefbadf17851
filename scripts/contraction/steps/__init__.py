"""The member's run directory and the steps run in it."""
