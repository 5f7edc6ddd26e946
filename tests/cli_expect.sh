#!/usr/bin/env bash
# cli_expect.sh ok|fail REGEX [--absent FILE] [--status N] -- COMMAND...: runs COMMAND,
# requires its exit status to be zero (ok) or non-zero (fail; exactly N when given), its output
# to match REGEX, and FILE (if given) not to exist afterwards (no partial output).
set -u
want=$1 regex=$2; shift 2
absent=""
status_want=""
if [ "$1" = "--absent" ]; then absent=$2; shift 2; fi
if [ "$1" = "--status" ]; then status_want=$2; shift 2; fi
[ "$1" = "--" ] && shift
out=$("$@" 2>&1); status=$?
echo "$out"
if [ "$want" = ok ] && [ $status -ne 0 ]; then echo "cli_expect: exit $status, expected 0"; exit 1; fi
if [ "$want" = fail ] && [ $status -eq 0 ]; then echo "cli_expect: exit 0, expected an error"; exit 1; fi
if [ -n "$status_want" ] && [ $status -ne "$status_want" ]; then
  echo "cli_expect: exit $status, expected $status_want"; exit 1
fi
if ! grep -Eq -- "$regex" <<<"$out"; then echo "cli_expect: output does not match: $regex"; exit 1; fi
if [ -n "$absent" ] && [ -e "$absent" ]; then echo "cli_expect: $absent exists"; exit 1; fi
exit 0
