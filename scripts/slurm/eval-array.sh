#!/usr/bin/env bash
# Runs an autograsp eval suite as a Slurm job array, one shard per array task,
# and a merge job that starts when every shard has ended.
#
#   scripts/slurm/eval-array.sh SUITE ARGS...
#
# SUITE and ARGS are those of `autograsp eval SUITE` (without --out and
# --shard, which this script sets). Settings, from the environment:
#   OUT          output directory on storage every node sees (required); shard I
#                writes OUT/shard_I, the merged report goes to OUT/merged,
#                logs to OUT/logs
#   SHARDS       number of shards (array tasks), default 4
#   AUTOGRASP    the autograsp binary as the nodes see it, default
#                <checkout>/build/bin/autograsp
#   SBATCH_ARGS  extra sbatch options for every job (partition, account, time...)
#   CPUS_PER_SHARD  CPUs per array task, default 1 (the evals time one core)
# Prints the array job's id and the merge job's id. The merge job's exit status
# is that of `autograsp report merge`: 0 all trials succeeded, 3 some trial
# failed, 1 the shards do not form one whole run (a shard died: see its log).
set -euo pipefail
if [[ $# -lt 1 || "$1" == "-h" || "$1" == "--help" ]]; then
  sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'
  [[ $# -lt 1 ]] && exit 2 || exit 0
fi
SUITE="$1"
shift
: "${OUT:?set OUT to the output directory (shared storage)}"
SHARDS="${SHARDS:-4}"
CPUS_PER_SHARD="${CPUS_PER_SHARD:-1}"
here="$(cd "$(dirname "$0")/../.." && pwd)"
AUTOGRASP="${AUTOGRASP:-$here/build/bin/autograsp}"
if ! [[ "$SHARDS" =~ ^[0-9]+$ ]] || (( SHARDS < 1 )); then
  echo "eval-array.sh: SHARDS must be a positive integer, got '$SHARDS'" >&2
  exit 2
fi
for a in "$@"; do
  case "$a" in
    --out|--out=*|--shard|--shard=*)
      echo "eval-array.sh: do not pass $a; the script sets --out and --shard" >&2
      exit 2 ;;
  esac
done
if [[ ! -x "$AUTOGRASP" ]]; then
  echo "eval-array.sh: $AUTOGRASP is not an executable (set AUTOGRASP)" >&2
  exit 2
fi
mkdir -p "$OUT/logs"
OUT="$(cd "$OUT" && pwd)"

# The shard command, quoted once for sbatch --wrap; the array task id is
# expanded on the node. Exit status 3 (a trial failed) is a result, not a
# crash: the task reports it, and the merge job runs whatever the shards ended with.
args=""
for a in "$@"; do args+=" $(printf '%q' "$a")"; done
shard_cmd="$(printf '%q' "$AUTOGRASP") eval $(printf '%q' "$SUITE")$args"
shard_cmd+=" --shard \${SLURM_ARRAY_TASK_ID}/$SHARDS --out $(printf '%q' "$OUT")/shard_\${SLURM_ARRAY_TASK_ID}"
# shellcheck disable=SC2086
array_id=$(sbatch --parsable ${SBATCH_ARGS:-} --job-name="ag-$SUITE" \
  --array="0-$((SHARDS - 1))" --cpus-per-task="$CPUS_PER_SHARD" \
  --output="$OUT/logs/shard_%a.log" --wrap="$shard_cmd")
array_id="${array_id%%;*}"

dirs=""
for ((i = 0; i < SHARDS; ++i)); do dirs+=" $(printf '%q' "$OUT/shard_$i")"; done
merge_cmd="$(printf '%q' "$AUTOGRASP") report merge --out $(printf '%q' "$OUT/merged")$dirs"
# shellcheck disable=SC2086
merge_id=$(sbatch --parsable ${SBATCH_ARGS:-} --job-name="ag-$SUITE-merge" \
  --dependency="afterany:$array_id" --cpus-per-task=1 \
  --output="$OUT/logs/merge.log" --wrap="$merge_cmd")
merge_id="${merge_id%%;*}"
echo "array job $array_id ($SHARDS shards of eval $SUITE), merge job $merge_id -> $OUT/merged"
