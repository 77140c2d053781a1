#!/usr/bin/env bash
# Plans each instance with every enhancement on, with each one off, and with all off (plain
# IDA*), and prints a Markdown table of the makespan, whether it is proven optimal, the nodes
# expanded, the seconds and the node rate. A run stops after LIMIT seconds (default 60).
#   examples/two-robot-cell/enhancements.sh [FASC] [LIMIT] [INSTANCE...]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
fasc="${1:-$here/../../build/fasc}"
limit="${2:-60}"
shift 2 2>/dev/null || shift $#
instances=("$@")
[ ${#instances[@]} -gt 0 ] || instances=(flashlight pump-flashlight pump-gearbox three-products)
configs=("all on|" "no Sort|--no-sort" "no Cycle|--no-cycle" "no Trans|--no-trans"
         "no Commute|--no-commute" "all off|--no-sort --no-cycle --no-trans --no-commute")
echo "| instance | enhancements | makespan | optimal | expanded | tt hits | commute prunes | seconds | nodes/s |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for inst in "${instances[@]}"; do
  for c in "${configs[@]}"; do
    name="${c%%|*}"
    flags="${c#*|}"
    # shellcheck disable=SC2086
    out="$("$fasc" run "$here/instances/$inst.fas" --time-limit "$limit" $flags 2>/dev/null || true)"
    echo "$out" | awk -v inst="$inst" -v name="$name" '
      /^makespan/ { m = $2; opt = ($3 == "(optimal)") ? "yes" : "no" }
      /^no schedule/ { m = "-"; opt = "no" }
      /^iterations/ { gsub(",", ""); e = $4; tt = $9; cp = $15 }
      /^seconds/ { gsub(",", ""); s = $2; r = $3 }
      END { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", inst, name, m, opt, e, tt, cp, s, r }'
  done
done
