#!/usr/bin/env bash
# expect_gate_failure.sh GATE -- COMMAND...
# Runs an `odeval gate` COMMAND on a deliberately wrong integrator; passes when
# it exits with 1 (a gate failed, not bad input) and its summary on stderr
# names GATE among the failed gates.
set -u
gate=$1
shift 2
stderr=$("$@" 2>&1 >/dev/null)
status=$?
fail=0
if [ "$status" -ne 1 ]; then echo "exit status $status, expected 1"; fail=1; fi
if ! grep -qE -- "failed:.* $gate( |\$)" <<<"$stderr"; then echo "gate $gate is not among the failed gates"; fail=1; fi
echo "stderr: $stderr"
exit $fail
