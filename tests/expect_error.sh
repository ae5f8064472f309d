#!/usr/bin/env bash
# expect_error.sh REGEX COMMAND...: passes when COMMAND exits non-zero without crashing (no signal,
# so no segfault or abort) and its output matches REGEX (extended, case-insensitive).
set -uo pipefail
regex=$1; shift
output=$("$@" 2>&1); rc=$?
if [ $rc -eq 0 ]; then echo "expected a non-zero exit, got 0"; echo "$output" | tail -5; exit 1; fi
if [ $rc -ge 128 ]; then echo "command crashed (exit $rc)"; echo "$output" | tail -20; exit 1; fi
if ! grep -Eiq -- "$regex" <<<"$output"; then echo "exit $rc but no message matching: $regex"; echo "$output" | tail -10; exit 1; fi
echo "exit $rc with: $(grep -Ei -m1 -- "$regex" <<<"$output")"
