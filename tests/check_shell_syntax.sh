#!/usr/bin/env bash
# Every shell script of the repository parses (bash -n): a script that is run only by hand or
# by a long benchmark otherwise breaks unseen (compare_liggghts.sh did, by an apostrophe inside
# a ${VAR:?message}). Usage: check_shell_syntax.sh SOURCE_DIR
set -uo pipefail
cd "${1:?source folder}"
status=0
count=0
while IFS= read -r -d '' f; do
  count=$((count + 1))
  if ! err=$(bash -n "$f" 2>&1); then
    echo "shell syntax: $f: $err"
    status=1
  fi
done < <(find . -path ./build -prune -o -path './build*' -prune -o -path ./.git -prune -o \
           \( -name '*.sh' -o -path ./.ci/run \) -type f -print0)
[ "$count" -gt 5 ] || { echo "shell syntax: only $count scripts found under $PWD"; exit 1; }
[ $status = 0 ] && echo "shell syntax: $count scripts parse"
exit $status
