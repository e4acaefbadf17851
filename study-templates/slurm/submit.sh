#!/bin/bash
{% if n_members %}# Submit study {{ study }}: the member array ({{ n_members }} tasks), then the report once the array has ended.
{% else %}# Submit study {{ study }}: every member has finished, so only the report job.
{% endif %}set -euo pipefail
cd "$(dirname "$0")"
command -v sbatch >/dev/null || { echo "submit.sh: sbatch not found: run this on the cluster's login node" >&2; exit 1; }
mkdir -p logs
{% if n_members %}array=$(sbatch --parsable members.sbatch)
array=${array%%;*}
report=$(sbatch --parsable --dependency=afterany:"$array" report.sbatch)
report=${report%%;*}
echo "study {{ study }}: member array job $array ({{ n_members }} tasks), report job $report (after the array)"
{% else %}report=$(sbatch --parsable report.sbatch)
report=${report%%;*}
echo "study {{ study }}: every member finished before; report job $report"
{% endif %}