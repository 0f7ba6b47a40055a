#!/usr/bin/env bash
# Runs a `handjog fuzz` campaign on a Slurm cluster: a job array with one task per
# shard (`handjog fuzz --shard K/N`, K = $SLURM_ARRAY_TASK_ID), then one job that
# merges the shards (`handjog fuzz merge`) once every task has succeeded
# (--dependency=afterok); with --wait, blocks until the merge is done and exits with
# the campaign's verdict. `scripts/fuzz-slurm.sh --help` for the arguments.
set -euo pipefail

me="fuzz-slurm.sh"
usage() {
  cat <<'EOF'
usage: scripts/fuzz-slurm.sh --traces N --shards S --out DIR [--seed X] [--cpus C]
                             [--handjog PATH] [--partition P] [--time T] [--wait]
                             [-- FUZZ FLAGS...]

Submits the campaign `handjog fuzz --traces N --seed X` as a Slurm job array of S
tasks (shard K of S each, 1 <= S <= min(N, 1000)), then a job that merges them.

  --traces N       the campaign's traces (required)
  --shards S       array tasks, one shard each (required)
  --out DIR        a folder every node sees (required): DIR/shard-K/ per shard,
                   DIR/fuzz.json and DIR/runs/ merged, DIR/slurm/ scripts and logs
  --seed X         the campaign's seed (default 1)
  --cpus C         CPUs per task, each shard's --jobs (default 1)
  --handjog PATH   the handjog binary, as the nodes see it (default: the one on PATH)
  --partition P    the partition to submit to (default: the cluster's default)
  --time T         each job's time limit, as sbatch --time takes it
  --wait           block until the merge is done; exit 0 when every property held,
                   1 when one was broken (as handjog fuzz does)
  -- FUZZ FLAGS    passed to every shard's handjog fuzz: --safety FILE,
                   --duration S, --shrink-runs N, --keep (not the flags above)

Exit codes: 0 submitted (or, with --wait, passed), 1 (with --wait) a property was
broken, 2 bad arguments, 3 Slurm refused or a job failed.
EOF
}
die() { echo "$me: $1" >&2; exit "${2:-2}"; }
positive() { [[ "$2" =~ ^[1-9][0-9]*$ ]] || die "$1 must be a positive whole number, not '$2'"; }

traces="" shards="" out="" seed=1 cpus=1 handjog="" partition="" time_limit="" wait=0
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --wait) wait=1; shift ;;
    --) shift; extra=("$@"); break ;;
    --traces|--shards|--out|--seed|--cpus|--handjog|--partition|--time)
      [ $# -ge 2 ] || die "$1 needs a value"
      case "$1" in
        --traces) traces="$2" ;;
        --shards) shards="$2" ;;
        --out) out="$2" ;;
        --seed) seed="$2" ;;
        --cpus) cpus="$2" ;;
        --handjog) handjog="$2" ;;
        --partition) partition="$2" ;;
        --time) time_limit="$2" ;;
      esac
      shift 2 ;;
    *) die "unknown argument '$1' (see $me --help)" ;;
  esac
done
[ -n "$traces" ] || die "--traces is required (see $me --help)"
[ -n "$shards" ] || die "--shards is required (see $me --help)"
[ -n "$out" ] || die "--out is required (see $me --help)"
positive --traces "$traces"
positive --shards "$shards"
positive --cpus "$cpus"
[[ "$seed" =~ ^[0-9]+$ ]] || die "--seed must be a whole number, not '$seed'"
[ "$shards" -le "$traces" ] || die "--shards $shards: more shards than --traces $traces"
# Slurm's default MaxArraySize is 1001 (indices 0..1000)
[ "$shards" -le 1000 ] || die "--shards $shards: at most 1000 array tasks"
for f in "${extra[@]}"; do
  case "$f" in
    --traces|--traces=*|--seed|--seed=*|--out|--out=*|--shard|--shard=*|--jobs|--jobs=*)
      die "$f after --: the script sets it (use $me's own flags)" ;;
  esac
done

# the binary and Slurm's clients
if [ -z "$handjog" ]; then
  handjog="$(command -v handjog || true)"
  [ -n "$handjog" ] || die "no handjog on PATH (give --handjog PATH)"
fi
[ -x "$handjog" ] || die "--handjog $handjog: not an executable file"
handjog="$(realpath "$handjog")"
for tool in sbatch squeue; do
  command -v "$tool" >/dev/null || die "$tool not found: Slurm's client tools are needed (Debian: slurm-client)" 3
done

out="$(realpath -m "$out")"
mkdir -p "$out/slurm" || die "--out $out: cannot create the folder" 3
rm -f "$out"/slurm/*.rc

# the shard task: a broken property (exit 1) is a result the merge reports, not a
# failed task; bad input (2) or a failed environment (3) fails the task
q() { printf '%q ' "$@"; }
qout="$(printf '%q' "$out")"
{
  echo '#!/usr/bin/env bash'
  echo 'k=$SLURM_ARRAY_TASK_ID'
  echo "$(q "$handjog" fuzz --traces "$traces" --seed "$seed" --jobs "$cpus" "${extra[@]}") \\"
  echo "  --shard \"\$k/$shards\" --out $qout/shard-\$k"
  echo 'rc=$?'
  echo "echo \$rc > $qout/slurm/shard-\$k.rc"
  echo '[ $rc -eq 1 ] && exit 0'
  echo 'exit $rc'
} > "$out/slurm/shard.sh"
dirs=()
for ((k = 1; k <= shards; ++k)); do dirs+=("$out/shard-$k"); done
{
  echo '#!/usr/bin/env bash'
  echo "$(q "$handjog" fuzz merge "${dirs[@]}" --out "$out")"
  echo 'rc=$?'
  echo "echo \$rc > $qout/slurm/merge.rc"
  echo 'exit $rc'
} > "$out/slurm/merge.sh"
chmod +x "$out/slurm/shard.sh" "$out/slurm/merge.sh"

common=()
[ -n "$partition" ] && common+=(--partition "$partition")
[ -n "$time_limit" ] && common+=(--time "$time_limit")
array_id="$(sbatch --parsable "${common[@]}" --job-name fuzz-shard --array "1-$shards" \
  --cpus-per-task "$cpus" --output "$out/slurm/shard-%a.log" "$out/slurm/shard.sh")" ||
  die "sbatch refused the shard array" 3
array_id="${array_id%%;*}"
merge_id="$(sbatch --parsable "${common[@]}" --job-name fuzz-merge --dependency "afterok:$array_id" \
  --kill-on-invalid-dep=yes --output "$out/slurm/merge.log" "$out/slurm/merge.sh")" ||
  die "sbatch refused the merge job (the shard array $array_id is queued)" 3
merge_id="${merge_id%%;*}"
echo "$me: shards: job array $array_id ($shards tasks), merge: job $merge_id -> $out/fuzz.json"
[ "$wait" -eq 1 ] || exit 0

# wait for the merge job to leave the queue (squeue lists finished jobs for a while)
while :; do
  state="$(squeue -h -j "$merge_id" -o %T 2>/dev/null || true)"
  case "$state" in
    ""|COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|PREEMPTED|BOOT_FAIL|DEADLINE) break ;;
  esac
  sleep 2
done
if [ ! -f "$out/slurm/merge.rc" ]; then
  failed=""
  for ((k = 1; k <= shards; ++k)); do
    rc="$(cat "$out/slurm/shard-$k.rc" 2>/dev/null || echo "?")"
    [ "$rc" = 0 ] || [ "$rc" = 1 ] || failed+=" $k (exit $rc, $out/slurm/shard-$k.log)"
  done
  die "the merge did not run (job $merge_id ${state:-left the queue}); shards that failed:${failed:- none recorded}" 3
fi
rc="$(cat "$out/slurm/merge.rc")"
cat "$out/slurm/merge.log"
case "$rc" in
  0|1) exit "$rc" ;;
  *) die "the merge failed (exit $rc, $out/slurm/merge.log)" 3 ;;
esac
