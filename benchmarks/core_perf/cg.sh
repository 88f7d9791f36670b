#!/bin/sh
# benchmarks/core_perf/cg.sh CASE [calls] [what]: callgrind of the core calls only (toggle-collect on the binding
# function); prints total Ir per call and the top inclusive functions.
calls=${2:-1}
what=${3:-boundary}
out=/tmp/cg.hperf.$$.out
valgrind --tool=callgrind --toggle-collect="*${what}_f64*" --callgrind-out-file=$out python benchmarks/core_perf/prof.py "$1" $calls $what >/dev/null 2>&1
total=$(callgrind_annotate $out 2>/dev/null | grep "PROGRAM TOTALS" | awk '{gsub(",","",$1); print $1}')
echo "$1 $what: $((total / calls)) Ir per call"
callgrind_annotate --inclusive=yes --threshold=100 $out 2>/dev/null | grep -E "^ *[0-9,]+ \(" | grep "eec::\|malloc\|free\|operator new" | head -${TOP:-14} | cut -c1-200
rm -f $out
