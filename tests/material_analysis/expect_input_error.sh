#!/bin/sh
# expect_input_error.sh REGEX COMMAND [ARGS...]
# Passes when COMMAND fails as an input error should: exit code 2 (InputError)
# or 100-115 (command-line parse error), no sanitizer report, and a message
# matching REGEX (extended regular expression) that names the file/line/key.
regex=$1
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" -eq 0 ]; then
    echo "expect_input_error: FAIL: exit code 0, expected an input error"; exit 1
fi
if printf '%s' "$out" | grep -q -E "AddressSanitizer|LeakSanitizer|runtime error:"; then
    echo "expect_input_error: FAIL: sanitizer report (exit code $rc)"; exit 1
fi
if [ "$rc" -ne 2 ] && { [ "$rc" -lt 100 ] || [ "$rc" -gt 115 ]; }; then
    echo "expect_input_error: FAIL: exit code $rc, expected 2 (input error) or 100-115 (option error)"; exit 1
fi
if ! printf '%s' "$out" | grep -q -E -- "$regex"; then
    echo "expect_input_error: FAIL: message does not match: $regex"; exit 1
fi
echo "expect_input_error: ok (exit code $rc)"
