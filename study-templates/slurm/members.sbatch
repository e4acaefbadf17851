#!/bin/bash
#SBATCH --job-name={{ study }}-members
#SBATCH --array={{ array }}
#SBATCH --ntasks={{ np }}
#SBATCH --cpus-per-task=1
#SBATCH --time={{ time_limit }}
#SBATCH --output={{ logs }}/member-%A_%a.out
{% if partition %}#SBATCH --partition={{ partition }}
{% endif %}# study {{ study }}: {{ n_members }} member(s), each `contraction member` on {{ np }} MPI rank(s) via {{ launcher }}.
# A member already finished exits at once; an interrupted one resumes from its last write.
set -euo pipefail
cd {{ root | q }}
member_dir=$(sed -n "${SLURM_ARRAY_TASK_ID}p" {{ members_txt | q }})
[ -n "$member_dir" ] || { echo "no member for array index $SLURM_ARRAY_TASK_ID" >&2; exit 1; }
if [ -f "$member_dir/{{ done_marker }}" ]; then echo "$member_dir: finished before"; exit 0; fi
{% if launcher == "srun" %}export PATH={{ bin | q }}:"$PATH"
{% endif %}exec {{ python | q }} -m contraction.cli member --run-dir "$member_dir" --np {{ np }}
