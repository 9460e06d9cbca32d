#!/bin/sh
# Mutation testing of the shared stages (issue 27 item 1): a benchmark, not part of CI.
# mutmut 3.8.1 (pip install -e '.[mutation]') reads [tool.mutmut] in pyproject.toml, copies
# aar_opt/ into mutants/ and runs each mutant against the tests that reach its function.
# Usage: results/mutation/run.sh [MODULE ...]   (default: every module, one after another;
# a module is a mutant-name prefix such as aar_opt.slots or aar_opt.model)
set -eu
cd "$(dirname "$0")/../.."
MUTMUT=${MUTMUT:-.venv/bin/mutmut}
CHILDREN=${CHILDREN:-2}
if [ "$#" -eq 0 ]; then
    set -- aar_opt.slots aar_opt.travel aar_opt.validate aar_opt.model aar_opt.geometry
fi
for module in "$@"; do
    echo "== $module  $(date -u +%FT%TZ)"
    nice -n 19 "$MUTMUT" run --max-children "$CHILDREN" "$module.*"
done
"$MUTMUT" results --all true > results/mutation/results.txt
