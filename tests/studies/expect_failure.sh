#!/usr/bin/env bash
# expect_failure.sh CODE REGEX OUTDIR -- COMMAND...
# Runs COMMAND; passes when it exits with CODE, its stderr matches REGEX, and
# OUTDIR holds no file afterwards (bad input must write nothing).
set -u
code=$1 regex=$2 outdir=$3
shift 4
rm -rf "$outdir"
stderr=$("$@" 2>&1 >/dev/null)
status=$?
fail=0
if [ "$status" -ne "$code" ]; then echo "exit status $status, expected $code"; fail=1; fi
if ! grep -qE -- "$regex" <<<"$stderr"; then echo "stderr does not match /$regex/"; fail=1; fi
if [ -d "$outdir" ] && [ -n "$(find "$outdir" -type f)" ]; then echo "files written in $outdir:"; find "$outdir" -type f; fail=1; fi
echo "stderr: $stderr"
exit $fail
