#!/usr/bin/env bash
# Compares the bundles of a built p2 repository with the expected list (name_version.qualifier, one per
# line). Qualifiers are stable: Central's jars never change and our own are forced (tycho-packaging).
# Prints what was added or lost; with --update, rewrites the list instead.
set -euo pipefail
repository="$1"
expected="$2"
actual="$(cd "$repository/plugins" && ls -1 ./*.jar | sed 's#^\./##; s#\.jar$##' | LC_ALL=C sort)"
if [ "${3:-}" = "--update" ]; then
    printf '%s\n' "$actual" > "$expected"
    echo "Wrote $(wc -l < "$expected") bundles to $expected"
    exit 0
fi
if ! diff_output="$(diff <(LC_ALL=C sort "$expected") <(printf '%s\n' "$actual"))"; then
    echo "The update site's bundle set changed (< expected, > built):" >&2
    echo "$diff_output" >&2
    echo "If the change is intended, run: releng/check-bundles.sh $repository $expected --update" >&2
    exit 1
fi
echo "Update site holds exactly the $(wc -l < "$expected") expected bundles."
