#!/bin/bash
#SBATCH --job-name={{ study }}-report
#SBATCH --ntasks=1
#SBATCH --time={{ time_limit }}
#SBATCH --output={{ logs }}/report-%j.out
{% if partition %}#SBATCH --partition={{ partition }}
{% endif %}# aggregation of study {{ study }}: runs after the member array (afterany), whatever the members' outcome.
set -euo pipefail
cd {{ root | q }}
exec {{ python | q }} -m contraction.cli report --study {{ study | q }} --runs-dir {{ runs_dir | q }}
