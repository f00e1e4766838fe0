#!/usr/bin/env bash
# slurm-check.sh — the cluster path of docs/cluster.md run against a real Slurm (issue 12).
#
#   RACEWAY=target/release/raceway bash scripts/slurm-check.sh
#
# What it does, in a temporary folder that it removes at the end:
#   1. installs Debian's slurm-wlm and munge if they are missing (apt-get; needs root), makes a
#      munge key, starts munged, writes a one-node slurm.conf (this host, its CPUs and memory
#      from `slurmd -C`, no cgroups, no accounting, KillWait=5 s, OverTimeLimit=0, every state
#      and spool folder in the temporary folder, its own ports) and starts slurmctld and slurmd
#      directly (no systemd), then waits until `sinfo` shows the node idle;
#   2. submits docs/cluster.md's job-array script for N = 3 shards of a small quickstart sweep,
#      every task with --resume (as a batch script should: it also starts a fresh folder).
#      Task 2 is submitted with a 1-minute time limit that it cannot meet, tasks 1 and 3 with
#      10 minutes, so that Slurm itself kills task 2: SIGTERM at the limit, SIGKILL KillWait
#      later. That is the real time-limit path; `scancel --signal=TERM` would only imitate
#      its first half. Slurm keeps time limits in whole minutes and checks them every 30 s,
#      so the kill comes 60 to 90 s after the task starts. The sweep is one speed × three
#      step caps (1e-5 s, 1e-6 s, 2e-5 s), one case a shard: shard 2's case (1 µs steps) is
#      the slow one that must outlast the limit, the other two take seconds, so the check
#      costs little more than that one case twice (in the shards and unsharded);
#   3. checks that task 2 ended in TIMEOUT, that its shard.json says "finished": false and that
#      `raceway merge` refuses the shards (exit code 1, "did not finish"); resubmits task 2
#      alone with the same arguments (--resume), merges, and compares with cmp every file of
#      the merged folder's top level against an unsharded `raceway sweep` of the same grid run
#      directly (not through Slurm): sweep.csv, sweep.json, plan.json, waterfall*.npy, ...;
#   4. stops what it started (jobs, slurmd, slurmctld, munged) on every way out (trap).
#
# `--install-only` does step 1 and stops (`slurm-check: installed (N s)` or the skip line).
#
# It prints one line: `slurm-check: ok (...)`, `slurm-check: FAILED: ...` (exit 1; the logs
# that tell why go to stderr first) or, where Slurm cannot be installed or started on this
# machine, `slurm-check: skipped: <why>` (exit 0). Progress goes to stderr.
#
# Environment: RACEWAY (default target/release/raceway under the repo root: the git work tree
# of the current folder, else this script's parent folder), SLURM_CHECK_DURATION (simulated
# time of each case, default "40 s": the slow case takes about 130 s of CPU with the debug
# binary and 90 s with the release one on this 2-core machine; the whole check about 4 minutes;
# raise it on a faster machine if task 2 finishes before its limit), SLURM_CHECK_KEEP=1 keeps
# the temporary folder.
set -uo pipefail

started_at=$SECONDS
say() { echo "  · $*" >&2; }
skip() { echo "slurm-check: skipped: $*"; exit 0; }
fail() { echo "slurm-check: FAILED: $*"; exit 1; }

# ---- the repo, the binary, the sweep -------------------------------------------------------
root=$(git rev-parse --show-toplevel 2>/dev/null) && [ -f "$root/scenes/quickstart-jeffcott.toml" ] ||
    root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
RACEWAY=${RACEWAY:-target/release/raceway}
case $RACEWAY in /*) ;; *) RACEWAY=$root/$RACEWAY ;; esac
# --install-only: step 1 alone (CI starts it first, so that apt's downloads overlap the build).
install_only=0
[ "${1:-}" = --install-only ] && install_only=1
if [ $install_only = 0 ]; then
    [ -x "$RACEWAY" ] || fail "no raceway binary at $RACEWAY (cargo build --release, or set RACEWAY)"
    "$RACEWAY" sweep --help 2>/dev/null | grep -q -- '--resume' || fail "$RACEWAY has no sweep --resume"
fi

N=3
scene=$root/scenes/quickstart-jeffcott.toml # absolute: the scene path is part of the plan
duration=${SLURM_CHECK_DURATION:-40 s}
# The sweep's arguments, the same for every task, the resubmission and the unsharded run: the
# quickstart Jeffcott rotor at one speed with three step caps. Shards hold the cases with
# index % N == K - 1, so shard 2 holds the 1 µs case alone (about 3 s of CPU per simulated
# second in debug): it must outlast the 60-90 s it takes Slurm to kill it. The records stay
# small (1 kHz, 3 channels).
sweep_args=("$scene" --speeds 5000rpm --duration "$duration" --settle "1 s"
    --vary 'simulation.max_step=1e-5s,1e-6s,2e-5s' --set 'output.rate="1 kHz"'
    --set 'output.channels=["disk.position"]' --channels disk.position.y --no-report)

# ---- the temporary folder and the exit trap ------------------------------------------------
tmp=$(mktemp -d /tmp/raceway-slurm-check.XXXXXX) || fail "cannot make a temporary folder"
pids=()   # daemons this script started, stopped in reverse order
jobs=()   # job ids submitted to our controller
cleanup() {
    local rc=$?
    if [ ${#jobs[@]} -gt 0 ] && [ -n "${SLURM_CONF:-}" ]; then
        scancel "${jobs[@]}" 2>/dev/null
        for _ in $(seq 30); do # let slurmd take the jobs' processes down before it goes
            [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
            sleep 1
        done
    fi
    for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null; done
    for p in "${pids[@]}"; do
        for _ in $(seq 20); do kill -0 "$p" 2>/dev/null || break; sleep 0.25; done
        kill -9 "$p" 2>/dev/null
    done
    if [ "${SLURM_CHECK_KEEP:-0}" = 1 ]; then echo "  · kept $tmp" >&2; else rm -rf "$tmp"; fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
cd "$tmp" || fail "cannot enter $tmp"
mkdir -p munge state spool log logs out

# ---- 1. Slurm and munge ---------------------------------------------------------------------
have_slurm() { command -v slurmctld && command -v slurmd && command -v sbatch && command -v munged; } >/dev/null
if ! have_slurm; then
    [ "$(id -u)" = 0 ] || skip "slurm-wlm and munge are not installed and this is not root"
    command -v apt-get >/dev/null || skip "slurm-wlm and munge are not installed and there is no apt-get"
    say "installing slurm-wlm and munge"
    apt-get update -q >log/apt.log 2>&1 || skip "apt-get update failed: $(tail -n 1 log/apt.log)"
    for p in slurm-wlm munge; do
        c=$(apt-cache policy "$p" 2>/dev/null | awk '/Candidate:/ {print $2}')
        [ -n "$c" ] && [ "$c" != "(none)" ] || skip "no Debian package $p here"
    done
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >>log/apt.log 2>&1 ||
        skip "apt-get install slurm-wlm munge failed: $(tail -n 1 log/apt.log)"
    have_slurm || skip "slurm-wlm installed no slurmctld, slurmd, sbatch or munged"
fi
[ $install_only = 1 ] && { echo "slurm-check: installed ($((SECONDS - started_at)) s)"; exit 0; }

# Never talk to another Slurm: our own config, no variables of an enclosing job.
for v in $(compgen -e | grep '^SLURM_' | grep -v '^SLURM_CHECK_'); do unset "$v"; done
export SLURM_CONF=$tmp/slurm.conf

# munge: our own key and socket (munged refuses root's defaults without --force)
dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 2>/dev/null && chmod 400 munge/munge.key
chmod 711 munge
munged -F --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.sock" \
    --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
    --log-file="$tmp/log/munged.log" >log/munged.out 2>&1 &
pids+=($!)
for _ in $(seq 20); do [ -S munge/munge.sock ] && break; sleep 0.25; done
munge -S "$tmp/munge/munge.sock" -n 2>/dev/null | unmunge -S "$tmp/munge/munge.sock" >/dev/null 2>&1 ||
    skip "munged does not start: $(grep -ih 'error' log/munged.out log/munged.log 2>/dev/null | tail -n 1)"

host=$(hostname -s)
node=$(slurmd -C 2>/dev/null | head -n 1) # NodeName=host CPUs=… Boards=… RealMemory=…
case $node in NodeName=*) ;; *) skip "slurmd -C does not describe this node: $(slurmd -C 2>&1 | tail -n 1)" ;; esac
cpus=$(sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' <<<"$node")
# ports of our own, away from a Slurm already on this host (6817/6818)
port=$((16817 + RANDOM % 2000 * 2))
cat >slurm.conf <<EOF
# one node, one partition, for scripts/slurm-check.sh only
ClusterName=raceway-check
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
MailProg=/bin/true
# no cgroups (often missing in containers) and no accounting
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
# the time limit: SIGTERM at the limit, SIGKILL 5 s later, no grace minutes
KillWait=5
OverTimeLimit=0
InactiveLimit=0
# keep ended jobs visible to scontrol for the checks
MinJobAge=3600
SlurmdTimeout=60
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=check Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

say "starting slurmctld and slurmd on $host (port $port, $cpus CPUs)"
slurmctld -D -c -f "$tmp/slurm.conf" >log/slurmctld.out 2>&1 &
pids+=($!)
sleep 1
slurmd -D -f "$tmp/slurm.conf" >log/slurmd.out 2>&1 &
pids+=($!)
why_not() { # the last error of a daemon that stopped
    grep -h -i -E 'fatal|error' "log/$1.out" "log/$1.log" 2>/dev/null | grep -v -i 'pmix\|mpi' | tail -n 1
}
idle=
for _ in $(seq 60); do
    kill -0 "${pids[1]}" 2>/dev/null || skip "slurmctld does not start: $(why_not slurmctld)"
    kill -0 "${pids[2]}" 2>/dev/null || skip "slurmd does not start: $(why_not slurmd)"
    [ "$(sinfo -h -n "$host" -o %T 2>/dev/null)" = idle ] && { idle=1; break; }
    sleep 1
done
[ -n "$idle" ] || skip "the node is not idle 60 s after slurmd started: $(sinfo -h -o '%T %E' 2>&1 | head -n 1)"

# ---- 2. the job array -----------------------------------------------------------------------
# The unsharded sweep to compare with, run directly (not through Slurm) beside the jobs: it
# keeps both CPUs busy, and the slower the shards, the surer task 2 outlasts its limit.
"$RACEWAY" sweep "${sweep_args[@]}" --jobs 1 --out "$tmp/out/unsharded" >log/unsharded.out 2>&1 &
unsharded=$!
pids+=("$unsharded") # stopped on the way out if still running

# docs/cluster.md's sweep.sbatch, for this node and this sweep, with --resume always
{
    cat <<EOF
#!/bin/bash
#SBATCH --job-name=raceway-sweep
#SBATCH --array=1-$N
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=$tmp/logs/sweep-%A_%a.log
set -euo pipefail
N=$N
EOF
    printf '%q sweep' "$RACEWAY"
    printf ' %q' "${sweep_args[@]}"
    printf ' \\\n    --jobs "$SLURM_CPUS_PER_TASK" --shard "$SLURM_ARRAY_TASK_ID/$N" \\\n'
    printf '    --out %q/out/shard-"$SLURM_ARRAY_TASK_ID" --resume\n' "$tmp"
} >sweep.sbatch

submit() { # sbatch options...: sets jid (not in a $(...): fail and jobs+= must reach this shell)
    jid=$(sbatch --parsable "$@" sweep.sbatch 2>log/sbatch.err) || fail "sbatch $*: $(tail -n 1 log/sbatch.err)"
    jid=${jid%%;*}
    jobs+=("$jid")
}
wait_for() { # job ids...: until none is pending or running (at most 20 minutes)
    local t0=$SECONDS
    while [ -n "$(squeue -h -j "$(IFS=,; echo "$*")" -o %i 2>/dev/null)" ]; do
        ((SECONDS - t0 < 1200)) || fail "jobs $* still running after 20 minutes"
        sleep 2
    done
}
field() { # task key: a field of `scontrol show job`
    scontrol -o show job "$1" 2>/dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1
}
logs_to_stderr() {
    for f in "$tmp"/logs/*.log; do [ -f "$f" ] && { echo "---- $f" >&2; tail -n 15 "$f" >&2; }; done
    echo "---- slurmd.log" >&2
    tail -n 15 log/slurmd.log >&2
}

# Task 2 first, so that it starts at once; 1 and 3 share the other CPU(s) in turn.
submit --array=2 --time=1
killed=$jid
submit --array=1,3
rest=$jid
say "submitted task 2 (job $killed, 1-minute limit) and tasks 1,3 (job $rest); running"
wait_for "$killed" "$rest"

state=$(field "${killed}_2" JobState)
run2=$(field "${killed}_2" RunTime)
if [ "$state" != TIMEOUT ]; then
    logs_to_stderr
    [ "$state" = COMPLETED ] &&
        fail "task 2 finished within its 1-minute time limit: make the cases longer (SLURM_CHECK_DURATION, now \"$duration\")"
    fail "task 2 ended $state, not TIMEOUT"
fi
for k in 1 3; do
    s=$(field "${rest}_$k" JobState)
    [ "$s" = COMPLETED ] || { logs_to_stderr; fail "task $k ended $s (exit $(field "${rest}_$k" ExitCode))"; }
done
log2=$(ls logs/sweep-"${killed}"_2.log)
grep -q 'DUE TO TIME LIMIT' "$log2" || { logs_to_stderr; fail "task 2's log does not say it was killed by its time limit"; }
grep -q '"finished": false' out/shard-2/shard.json ||
    { logs_to_stderr; fail "task 2 was killed but its shard.json does not say \"finished\": false"; }
interrupted=$(sed -n 's/^interrupted: \([0-9]*\) of the \([0-9]*\) cases.*/\1 of \2/p' "$log2")
[ -n "$interrupted" ] || { logs_to_stderr; fail "task 2 did not report its interrupted cases (exit 3) before KillWait ran out"; }
say "task 2 killed by its time limit after $run2 ($interrupted cases unfinished); tasks 1 and 3 completed"

"$RACEWAY" merge out/early out/shard-1 out/shard-2 out/shard-3 >log/merge-early.out 2>&1
rc=$?
[ $rc = 1 ] && grep -q 'did not finish' log/merge-early.out ||
    { cat log/merge-early.out >&2; fail "merge of the unfinished shards exited $rc, not 1 with \"did not finish\""; }
say "merge refuses the shards: $(grep -m 1 'did not finish' log/merge-early.out | cut -c 1-120)"

# ---- 3. resubmit task 2, merge, compare -----------------------------------------------------
submit --array=2
again=$jid
say "resubmitted task 2 (job $again) with --resume"
wait_for "$again"
s=$(field "${again}_2" JobState)
[ "$s" = COMPLETED ] || { logs_to_stderr; fail "the resubmitted task 2 ended $s"; }
grep -q '"finished": true' out/shard-2/shard.json || fail "the resumed shard.json does not say \"finished\": true"
resumed=$(sed -n 's/^resumed the sweep in [^:]*: \(.*\)$/\1/p' logs/sweep-"${again}"_2.log | tail -n 1)
grep -q 'continued from their checkpoints' <<<"$resumed" && ! grep -q ' 0 continued' <<<"$resumed" ||
    { logs_to_stderr; fail "the resubmitted task continued no case from a checkpoint ($resumed)"; }

wait "$unsharded"
rc=$?
[ $rc = 0 ] || { cat log/unsharded.out >&2; fail "the unsharded sweep exited $rc"; }
"$RACEWAY" merge out/merged out/shard-1 out/shard-2 out/shard-3 >log/merge.out 2>&1 ||
    { cat log/merge.out >&2; fail "merge exited $?"; }
same=0
for f in out/unsharded/*; do
    [ -f "$f" ] || continue
    b=$(basename "$f")
    cmp -s "$f" "out/merged/$b" || fail "merged $b differs from the unsharded sweep's ($(cmp "$f" "out/merged/$b" 2>&1 | head -n 1))"
    same=$((same + 1))
done
for f in sweep.csv sweep.json plan.json waterfall.npy; do
    [ -f "out/unsharded/$f" ] || fail "the unsharded sweep wrote no $f"
done
cases=$(sed -n 's/^sweep of \([0-9]*\) cases.*/\1/p' log/unsharded.out)
# merge always writes the report (the unsharded run was told --no-report); nothing else extra
for f in out/merged/*; do
    b=$(basename "$f")
    [ -f "$f" ] && [ "$b" != report.html ] && [ ! -f "out/unsharded/$b" ] && fail "merge wrote $b, the unsharded sweep did not"
done

echo "slurm-check: ok ($N shards of $cases cases on Slurm $(sinfo -V | awk '{print $2}'); task 2 killed by its 1-minute time limit after $run2 with $interrupted cases unfinished, merge refused it; resubmitted with --resume: $resumed; merged = unsharded, $same files identical (cmp); $((SECONDS - started_at)) s)"
