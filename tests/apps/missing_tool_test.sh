#!/usr/bin/env bash
# The tool checks of the script tests: with chromium out of reach (an empty
# PATH), study_html_chromium.sh must fail under CI=true and skip loudly
# (exit 77, a SKIPPED line) otherwise; memory_check.sh must fail when
# tetopt improve crashes. Usage: missing_tool_test.sh TETOPT WORKDIR
set -uo pipefail
tetopt=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
bash=$(command -v bash)
rm -rf "$work"
mkdir -p "$work"
fail=0

env -i PATH=/nonexistent CI=true "$bash" "$here/study_html_chromium.sh" "$tetopt" "$work/html" 2>"$work/ci.err"
status=$?
if [ "$status" -ne 1 ] || ! grep -q "FAILED: chromium is not installed and CI=true" "$work/ci.err"; then
  echo "CI=true without chromium: exit $status, stderr: $(cat "$work/ci.err")"; fail=1
fi
env -i PATH=/nonexistent "$bash" "$here/study_html_chromium.sh" "$tetopt" "$work/html" 2>"$work/local.err"
status=$?
if [ "$status" -ne 77 ] || ! grep -q "SKIPPED: chromium is not installed" "$work/local.err"; then
  echo "local run without chromium: exit $status, stderr: $(cat "$work/local.err")"; fail=1
fi

# A tetopt whose improve dies of SIGSEGV; generate is the real one.
cat >"$work/crashing_tetopt" <<SCRIPT
#!$bash
if [ "\$1" = improve ]; then kill -SEGV \$\$; fi
exec "$tetopt" "\$@"
SCRIPT
chmod +x "$work/crashing_tetopt"
"$bash" "$here/memory_check.sh" "$work/crashing_tetopt" "$work/memory" 2000 >"$work/memory.out" 2>"$work/memory.err"
status=$?
if [ "$status" -eq 0 ] || ! grep -q "exited with status 139" "$work/memory.err"; then
  echo "memory_check.sh with a crashing improve: exit $status, stderr: $(cat "$work/memory.err")"; fail=1
fi
[ "$fail" -eq 0 ] && echo "missing tools and crashes are failures"
exit "$fail"
