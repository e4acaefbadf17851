"""Studies of many members: sweeps, SLURM, reports, mesh convergence."""
