#!/usr/bin/env bash
# Runs every fuzz target of BUILD_DIR/bin for SECONDS each (default 30), all at once
# (one per core: the targets are independent), starting from the seeds in
# tests/fuzz/corpus/<target>/ (if any); new inputs go to BUILD_DIR/corpus/<target>/.
# Any finding (a crash, a sanitizer report, a leak, a timeout) fails: the reproducer
# is written to BUILD_DIR/findings/.
set -euo pipefail
build=${1:?usage: tests/fuzz/run.sh BUILD_DIR [SECONDS]}
seconds=${2:-30}
root=$(cd "$(dirname "$0")/../.." && pwd)
shopt -s nullglob
targets=("$build"/bin/*_fuzz)
if [ ${#targets[@]} -eq 0 ]; then
  echo "fuzz: no targets in $build/bin" >&2
  exit 1
fi
mkdir -p "$build/findings"
pids=()
for t in "${targets[@]}"; do
  name=$(basename "$t")
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  seeds=()
  [ -d "$root/tests/fuzz/corpus/$name" ] && seeds=("$root/tests/fuzz/corpus/$name")
  echo "fuzz: $name for ${seconds} s"
  "$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$name-" "$corpus" "${seeds[@]}" >"$build/$name.log" 2>&1 &
  pids+=($!)
done
failed=0
for i in "${!targets[@]}"; do
  name=$(basename "${targets[$i]}")
  if ! wait "${pids[$i]}"; then
    tail -n 40 "$build/$name.log" >&2
    echo "fuzz: $name found a problem (reproducer in $build/findings/)" >&2
    failed=1
    continue
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/$name.log" | sed "s/^/fuzz: $name /"
done
exit "$failed"
