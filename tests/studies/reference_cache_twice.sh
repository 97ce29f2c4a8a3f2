#!/usr/bin/env bash
# reference_cache_twice.sh WORKDIR TABLES -- COMMAND...
# Runs COMMAND twice with one fresh --cache-dir (WORKDIR/cache), writing to
# WORKDIR/first and WORKDIR/second. Passes when the first run solves
# references and reports none from the cache, the second solves none and gets
# them all from the cache (on stderr and in the manifest of the first of
# TABLES), and every table of TABLES (comma-separated names, without
# wall-time columns) is the same both times.
set -u
work=$1
IFS=, read -r -a tables <<<"$2"
table=${tables[0]}
shift 3
rm -rf "$work"
mkdir -p "$work"
fail=0
for run in first second; do
  "$@" --cache-dir "$work/cache" --out "$work/$run" -q >"$work/$run.stdout" 2>"$work/$run.stderr"
  status=$?
  echo "$run run (exit $status): $(grep 'references:' "$work/$run.stderr")"
  if [ "$status" -ne 0 ]; then cat "$work/$run.stderr"; fail=1; fi
done
first=$(sed -n 's/.*references: \([0-9]*\) solved, \([0-9]*\) from the cache.*/\1 \2/p' "$work/first.stderr")
second=$(sed -n 's/.*references: \([0-9]*\) solved, \([0-9]*\) from the cache.*/\1 \2/p' "$work/second.stderr")
read -r solved1 hits1 <<<"$first"
read -r solved2 hits2 <<<"$second"
if [ -z "$first" ] || [ -z "$second" ]; then echo "no 'references: N solved, M from the cache' line"; exit 1; fi
if [ "$solved1" -eq 0 ] || [ "$hits1" -ne 0 ]; then echo "first run: expected solves and no cache hits"; fail=1; fi
if [ "$solved2" -ne 0 ]; then echo "second run: expected zero reference solves, got $solved2"; fail=1; fi
if [ "$hits2" -ne "$solved1" ]; then echo "second run: expected $solved1 cache hits, got $hits2"; fail=1; fi
if ! grep -q '"reference_solves": 0,' "$work/second/$table.json"; then
  echo "second run: manifest of $table.json lacks \"reference_solves\": 0"
  fail=1
fi
if ! grep -q "\"reference_cache_hits\": $solved1," "$work/second/$table.json"; then
  echo "second run: manifest of $table.json lacks \"reference_cache_hits\": $solved1"
  fail=1
fi
for t in "${tables[@]}"; do
  if ! cmp -s "$work/first/$t.csv" "$work/second/$t.csv"; then
    echo "$t.csv differs between the runs:"
    diff "$work/first/$t.csv" "$work/second/$t.csv" | head -20
    fail=1
  fi
done
exit $fail
