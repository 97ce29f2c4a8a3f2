#!/usr/bin/env bash
# incomplete_study.sh OUTDIR TABLE REGEX -- COMMAND...
# Runs COMMAND --out OUTDIR for a study some of whose references fail.
# Passes when it exits 3 (incomplete), OUTDIR/TABLE.csv was written, a row of
# it matches REGEX (the failure, named by the solver's flag), and another row
# is "ok" (the rest of the study went on).
set -u
out=$1 table=$2 regex=$3
shift 4
rm -rf "$out"
"$@" --out "$out" >"$out.stdout" 2>"$out.stderr"
status=$?
fail=0
if [ "$status" -ne 3 ]; then echo "exit status $status, expected 3 (incomplete)"; cat "$out.stderr"; fail=1; fi
csv="$out/$table.csv"
if [ ! -f "$csv" ]; then echo "$csv was not written"; exit 1; fi
if ! grep -qE -- "$regex" "$csv"; then echo "no row of $csv matches /$regex/"; fail=1; fi
if ! grep -qE ',ok(,|$)' "$csv"; then echo "no row of $csv is ok: the study did not go on"; fail=1; fi
echo "exit status $status; the failure rows:"
grep -E -- "$regex" "$csv" | head -3
exit $fail
