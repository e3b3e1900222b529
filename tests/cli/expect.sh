#!/usr/bin/env bash
# expect.sh CODE PATTERN COMMAND...: runs COMMAND, passes when it exits with CODE and its output (stdout and stderr)
# matches the extended regular expression PATTERN.
code=$1
pattern=$2
shift 2
output=$("$@" 2>&1)
actual=$?
if [ "$actual" -ne "$code" ]; then
  printf 'expected exit code %s, got %s\n%s\n' "$code" "$actual" "$output"
  exit 1
fi
if ! printf '%s\n' "$output" | grep -Eq -- "$pattern"; then
  printf 'output does not match /%s/:\n%s\n' "$pattern" "$output"
  exit 1
fi
