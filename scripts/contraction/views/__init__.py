"""Pictures of a run (ParaView)."""
