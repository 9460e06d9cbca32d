#!/bin/sh
# Run one test file against given mutants of the last mutmut run, to show that a new test
# kills them: results/mutation/verify.sh tests/test_slots_mutants.py NAME [NAME ...]
# (NAME as `mutmut results` prints it; "" runs the unmutated code, which must pass).
# The file is copied into mutants/ and run there with MUTANT_UNDER_TEST set, as mutmut does.
set -u
cd "$(dirname "$0")/../.."
file=$1
shift
cp "$file" "mutants/$file"
out=$(mktemp)
cd mutants
for name in "$@"; do
    if MUTANT_UNDER_TEST=$name nice -n 19 ../.venv/bin/python -m pytest -q -x \
            -p no:cacheprovider "$file" > "$out" 2>&1; then
        echo "survived $name"
    else
        echo "killed   $name  $(grep -m1 -o 'FAILED [^ ]*' "$out")"
    fi
done
rm -f "$out"
