#!/usr/bin/env bash
# Tests scripts/slurm/eval-array.sh on a real Slurm: starts a private
# single-node cluster on this machine (slurmctld, slurmd and munged in the
# foreground as root, configured in a temporary directory, on free ports),
# submits a 4-shard pick-place eval, waits for its merge job, and checks the
# merged report against the unsharded run of the same suite: equal apart from
# wall-clock times. Bounded in time; everything is stopped and removed at exit.
#
#   scripts/slurm/test-local.sh [BUILD_DIR]
#
# Where Slurm cannot start (not root, daemons refused) it prints
# "SKIPPED: <reason>" and exits 0, unless AUTOGRASP_REQUIRE_SLURM=1 (then 1).
# AUTOGRASP_SKIP_SLURM=1 skips it outright. TRIALS (default 8) and SEED
# (default 4100) choose the suite.
set -uo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD_DIR="${1:-$here/build}"
AUTOGRASP="$(cd "$BUILD_DIR" && pwd)/bin/autograsp"
TRIALS="${TRIALS:-8}"
SEED="${SEED:-4100}"
TIME_LIMIT_S="${TIME_LIMIT_S:-900}"

skip() {
  echo "test-local.sh: SKIPPED: $*"
  if [[ "${AUTOGRASP_REQUIRE_SLURM:-0}" == "1" ]]; then exit 1; fi
  exit 0
}
fail() {
  echo "test-local.sh: FAILED: $*" >&2
  exit 1
}
[[ "${AUTOGRASP_SKIP_SLURM:-0}" == "1" ]] && skip "AUTOGRASP_SKIP_SLURM=1"
[[ "$(id -u)" -eq 0 ]] || skip "needs root to run slurmd"
[[ -x "$AUTOGRASP" ]] || fail "$AUTOGRASP is not built"
"$here/scripts/install-deps" --slurm >/dev/null || skip "cannot install slurm-wlm, munge, jq"

# Under $TMPDIR (or /tmp). munged's socket lives in here, and a Unix socket
# path may not exceed 107 bytes: a $TMPDIR too deep for it gives way to /tmp.
# A machine that cannot make a temporary directory is broken: that fails.
D="$(mktemp -d -t autograsp-slurm.XXXXXX)" || fail "cannot create a temporary directory"
if (( ${#D} + 20 > 107 )); then
  rm -rf "$D"
  D="$(mktemp -d -p /tmp autograsp-slurm.XXXXXX)" || fail "cannot create a directory in /tmp"
fi
chmod 700 "$D"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  if [[ "${KEEP:-0}" == "1" ]]; then echo "test-local.sh: kept $D"; else rm -rf "$D"; fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM

free_port() {
  local p
  for p in $(shuf -i 20000-40000 -n 50); do
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then echo "$p"; return; fi
  done
  return 1
}
ctld_port="$(free_port)" || skip "no free port"
slurmd_port="$(free_port)" || skip "no free port"
[[ "$ctld_port" != "$slurmd_port" ]] || slurmd_port=$((ctld_port + 1))
host="$(hostname -s)"
mkdir -p "$D/state" "$D/spool" "$D/munge"
chmod 700 "$D/munge"
dd if=/dev/urandom of="$D/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$D/munge/munge.key"
sock="$D/munge/munge.socket"
cat >"$D/slurm.conf" <<CONF
ClusterName=autograsp-test
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MailProg=/bin/true
MinJobAge=3600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$D/slurm.conf"

munged --foreground --force --socket="$sock" --key-file="$D/munge/munge.key" \
  --pid-file="$D/munge/munged.pid" --log-file="$D/munge/munged.log" \
  --seed-file="$D/munge/munged.seed" >"$D/munge/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [[ -S "$sock" ]] && break; sleep 0.1; done
[[ -S "$sock" ]] || skip "munged did not start: $(tail -3 "$D/munge/munged.log" 2>/dev/null)"
slurmctld -D -f "$D/slurm.conf" >"$D/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$D/slurm.conf" >"$D/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 60); do
  if sinfo -h -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; then up=1; break; fi
  sleep 0.5
done
if [[ $up -ne 1 ]]; then
  skip "the local cluster did not come up: $(tail -2 "$D/slurmctld.log" "$D/slurmd.log" 2>/dev/null | tr '\n' ' ')"
fi
echo "test-local.sh: single-node Slurm up ($host, ports $ctld_port/$slurmd_port, $(nproc) CPUs)"

start=$(date +%s)
OUT="$D/sharded" SHARDS=4 AUTOGRASP="$AUTOGRASP" \
  "$here/scripts/slurm/eval-array.sh" pick-place --trials "$TRIALS" --seed "$SEED" \
  >"$D/submit.out" 2>&1 || fail "eval-array.sh: $(cat "$D/submit.out")"
cat "$D/submit.out"
merge_id="$(sed -n 's/.*merge job \([0-9]*\).*/\1/p' "$D/submit.out")"
[[ -n "$merge_id" ]] || fail "no merge job id in: $(cat "$D/submit.out")"

state=""
while :; do
  state="$(scontrol show job "$merge_id" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
  case "$state" in COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY) break ;; esac
  if (( $(date +%s) - start > TIME_LIMIT_S )); then
    squeue
    fail "the merge job $merge_id did not end within ${TIME_LIMIT_S} s (state '$state')"
  fi
  sleep 2
done
sharded_s=$(( $(date +%s) - start ))
# The unsharded run, on this machine, after the cluster's (the two timings
# must not share the cores).
whole_start=$(date +%s)
"$AUTOGRASP" eval pick-place --trials "$TRIALS" --seed "$SEED" --out "$D/whole" \
  >"$D/whole.log" 2>&1
whole_rc=$?
[[ $whole_rc -eq 0 || $whole_rc -eq 3 ]] || fail "unsharded eval exited $whole_rc: $(tail -3 "$D/whole.log")"

whole_s=$(( $(date +%s) - whole_start ))
merge_rc="$(scontrol show job "$merge_id" | sed -n 's/.*ExitCode=\([0-9]*\):.*/\1/p')"
echo "test-local.sh: merge job $merge_id $state, exit $merge_rc (unsharded run: exit $whole_rc)"
cat "$D/sharded/logs/merge.log"
[[ "$merge_rc" == "$whole_rc" ]] || fail "merge exit $merge_rc, unsharded exit $whole_rc; logs: $(tail -n 3 "$D"/sharded/logs/*.log)"

jq -S 'del(.timings_ms)' "$D/whole/summary.json" >"$D/whole.summary"
jq -S 'del(.timings_ms)' "$D/sharded/merged/summary.json" >"$D/merged.summary"
jq -c -S 'del(.timings_ms, .wall_time_s)' "$D/whole/trials.jsonl" >"$D/whole.trials"
jq -c -S 'del(.timings_ms, .wall_time_s)' "$D/sharded/merged/trials.jsonl" >"$D/merged.trials"
diff -u "$D/whole.summary" "$D/merged.summary" || fail "merged summary.json differs from the unsharded run's"
diff -u "$D/whole.trials" "$D/merged.trials" || fail "merged trials.jsonl differs from the unsharded run's"
n=$(wc -l <"$D/merged.trials")
[[ "$n" -eq "$TRIALS" ]] || fail "merged report has $n trials, expected $TRIALS"
cpus=$(nproc)
echo "test-local.sh: PASSED: 4 Slurm shards of pick-place ($TRIALS trials, seed $SEED) merge to the unsharded report"
echo "test-local.sh: throughput: Slurm, 4 shards on $cpus CPUs: ${sharded_s} s wall," \
  "$(( TRIALS * 3600 / (sharded_s * cpus) )) trials/hour/core; one process, one core: ${whole_s} s," \
  "$(( TRIALS * 3600 / whole_s )) trials/hour (ratio of per-core throughputs," \
  "Slurm/one process: $(awk -v a="$sharded_s" -v b="$whole_s" -v c="$cpus" 'BEGIN { printf "%.2f", b / (a * c) }'))"
