#!/usr/bin/env bash
# A one-node Slurm cluster on loopback in a temporary folder (slurmctld + slurmd,
# AuthType=auth/none, free ports), a 4-shard fuzz campaign submitted through
# scripts/fuzz-slurm.sh --wait, and the merged fuzz.json and replay files compared
# with a local unsharded run of the same campaign; then a campaign whose shards fail
# must cancel its merge and name them. The daemons are stopped by their pid files on
# every exit. Skips (exit 77) only where Slurm is not installed and
# cannot be (outside CI); in CI (CI=true) a missing Slurm fails.
#
#   tests/integration/fuzz_slurm_test.sh HANDJOG_BINARY
set -euo pipefail

root="$(cd "$(dirname "$0")/../.." && pwd)"
handjog="$(realpath "${1:?usage: fuzz_slurm_test.sh HANDJOG_BINARY}")"
me="fuzz_slurm_test"
start_s=$SECONDS

for tool in slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" >/dev/null; then
    if [ "${CI:-}" = true ]; then
      echo "$me: FAIL: $tool not found; scripts/install-deps.sh --test installs slurm-wlm" >&2
      exit 1
    fi
    echo "$me: SKIP: Slurm is not installed ($tool not found; scripts/install-deps.sh --test installs slurm-wlm)"
    exit 77
  fi
done

tmp="$(mktemp -d "${TMPDIR:-/tmp}/handjog-slurm.XXXXXX")"
ok=0
stop() {
  # the daemons this test started, by their pid files, never by name
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid"; do
    [ -f "$pidfile" ] || continue
    pid="$(cat "$pidfile")"
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$ok" -eq 1 ]; then
    rm -rf "$tmp"
  else
    for log in "$tmp"/slurmctld.log "$tmp"/slurmd.log "$tmp"/slurm-out/slurm/*.log; do
      [ -f "$log" ] && { echo "--- $log (last lines)"; tail -n 20 "$log"; }
    done
    echo "$me: left $tmp to look at" >&2
  fi
}
trap stop EXIT

# two free TCP ports on loopback, off Slurm's defaults (6817/6818)
free_port() {
  local p
  for _ in $(seq 200); do
    p=$((20000 + RANDOM % 30000))
    [ "$p" = "${1:-}" ] && continue
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then echo "$p"; return; fi
  done
  echo "$me: no free port found" >&2
  exit 1
}
ctld_port="$(free_port)"
slurmd_port="$(free_port "$ctld_port")"
[ -n "$ctld_port" ] && [ -n "$slurmd_port" ] || exit 1

host="$(hostname -s)"
user="$(id -un)"
cpus="$(nproc)"
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" <<EOF
ClusterName=handjogtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/none
CredType=cred/none
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  state="$(sinfo -h -o %T 2>/dev/null || true)"
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || { echo "$me: FAIL: the node is '${state:-not there}', not idle, after 30 s" >&2; exit 1; }
echo "$me: cluster up in $((SECONDS - start_s)) s (ports $ctld_port, $slurmd_port)"

# the campaign: zones off, so that there are failures and shrunk replays to merge
# (runs 2 and 11 of seed 6, 3 s each, cross walls: shards 3 and 4 of 4)
cd "$root"
flags=(--safety tests/fixtures/safety_zones_off.yaml --duration 3 --shrink-runs 4)
set +e
scripts/fuzz-slurm.sh --handjog "$handjog" --traces 12 --seed 6 --shards 4 \
  --out "$tmp/slurm-out" --wait -- "${flags[@]}"
slurm_rc=$?
"$handjog" fuzz --traces 12 --seed 6 --jobs 2 --out "$tmp/local" "${flags[@]}" > "$tmp/local.log"
local_rc=$?
set -e
echo "$me: campaign through Slurm exit $slurm_rc, local exit $local_rc"
[ "$local_rc" -eq 1 ] || { echo "$me: FAIL: the local campaign should break a property (exit 1), gave $local_rc" >&2; exit 1; }
[ "$slurm_rc" -eq "$local_rc" ] || { echo "$me: FAIL: fuzz-slurm.sh exit $slurm_rc, not $local_rc" >&2; exit 1; }

# the same report but for the wall time and the threads (one key a line: dump(2))
strip() { grep -v -e '^  "wall_time_s":' -e '^  "jobs":' "$1"; }
if ! diff <(strip "$tmp/local/fuzz.json") <(strip "$tmp/slurm-out/fuzz.json"); then
  echo "$me: FAIL: the merged fuzz.json differs from the local one (above)" >&2
  exit 1
fi
grep -q '"failures": \[$' "$tmp/local/fuzz.json" || { echo "$me: FAIL: no failures to compare" >&2; exit 1; }
if ! diff -r "$tmp/local/runs" "$tmp/slurm-out/runs"; then
  echo "$me: FAIL: the merged replay files differ from the local ones (above)" >&2
  exit 1
fi
echo "$me: 4 shards through Slurm merged = the local campaign ($(ls "$tmp/local/runs" | wc -l) replay files)"

# a shard that fails (bad input, exit 2) cancels the merge, and --wait says which
set +e
scripts/fuzz-slurm.sh --handjog "$handjog" --traces 2 --shards 2 --out "$tmp/bad" --wait \
  -- --safety "$tmp/no_such_safety.yaml" 2> "$tmp/bad.err"
bad_rc=$?
set -e
cat "$tmp/bad.err"
[ "$bad_rc" -eq 3 ] || { echo "$me: FAIL: a failed shard should give exit 3, gave $bad_rc" >&2; exit 1; }
grep -q "the merge did not run .*shards that failed: 1 (exit 2, .*shard-1.log) 2 (exit 2, " "$tmp/bad.err" ||
  { echo "$me: FAIL: fuzz-slurm.sh did not name the failed shards" >&2; exit 1; }
echo "$me: PASS in $((SECONDS - start_s)) s"
ok=1
