#!/bin/bash
# Compares two folders of scripts/same-outputs-record.sh byte for byte. Ignored: .qualmdp.lock, the
# timings and ids of the run records (run.json, compare.json, --json), the timing columns of a
# comparison's table (learn and solve seconds, their ratio) and its solve-time chart, and the times
# in progress lines and "learn/solve N s". EXPECTED lists the files whose change is meant.
# Usage: scripts/same-outputs-compare.sh BASE NEW (absolute paths)
B=$1; N=$2; fail=0
norm() { sed -E "s|$1|DIR|g; s/(solve|learn) [0-9.e+-]+ s/\1 T s/g; s/: [0-9.]+ s$/: T s/" "$2"; }
jqnorm() { python3 - "$1" "$2" <<'PY'
import json,sys
d=json.load(open(sys.argv[1]))
DROP={'timingsMillis','timings','createdAt','started','finished','startedAt','finishedAt','host','pid','id','runId','session','elapsedMillis','learnSeconds','solveSeconds','gridOverModelSolve','solveRatio','wallSeconds','durationMillis','date','time'}
def walk(x):
    TIMED={'comparison-solve-time.png','table.csv','table.md'}
    if isinstance(x,dict) and x.get('name') in TIMED: x={k:v for k,v in x.items() if k not in ('bytes','sha256')}
    if isinstance(x,dict): return {k:walk(v) for k,v in x.items() if k not in DROP}
    if isinstance(x,list): return [walk(v) for v in x]
    if isinstance(x,str): return x.replace(sys.argv[2],'DIR')
    return x
print(json.dumps(walk(d),indent=1,sort_keys=True))
PY
}
EXPECTED=${EXPECTED-"./help-abstract.out ./help-compare.out ./help-learn.out ./help-run.out"}
cd $B
for f in $(find . -type f ! -name .qualmdp.lock | sort); do
  g=$N/$f
  case " $EXPECTED " in *" $f "*) cmp -s $f $g && echo "expected a help change but identical: $f" || echo "expected help change: $f ($(diff $f $g | grep -c '^[<>]') lines)"; continue ;; esac
  if [ ! -f "$g" ]; then echo "MISSING in new: $f"; fail=1; continue; fi
  case "$f" in
    *run.json|*run-json.out|*learn-json.out) if ! diff <(jqnorm $f $B) <(jqnorm $g $N) >/dev/null; then echo "DIFF (json, timings aside): $f"; diff <(jqnorm $f $B) <(jqnorm $g $N) | head -10; fail=1; fi ;;
    *compare.json) if ! diff <(jqnorm $f $B) <(jqnorm $g $N) >/dev/null; then echo "DIFF (json, timings aside): $f"; diff <(jqnorm $f $B) <(jqnorm $g $N) | head -10; fail=1; fi ;;
    *table.csv) if ! diff <(cut -d, -f1-5,9- $f) <(cut -d, -f1-5,9- $g) >/dev/null; then echo "DIFF (timing columns aside): $f"; fail=1; fi ;;
    *table.md|./compare*.out) if ! diff <(norm $B $f | awk -F'|' 'NF>8{OFS="|"; $7=$8=$9="T"} {print}') <(norm $N $g | awk -F'|' 'NF>8{OFS="|"; $7=$8=$9="T"} {print}') >/dev/null; then echo "DIFF (timing columns aside): $f"; diff <(norm $B $f) <(norm $N $g) | head -6; fail=1; fi ;;
    *comparison-solve-time.png) echo "skipped (a chart of solve times): $f" ;;
    *.png|*.bin) cmp -s $f $g || { echo "DIFF (binary): $f"; fail=1; } ;;
    *) if ! diff <(norm $B $f) <(norm $N $g) >/dev/null; then echo "DIFF: $f"; diff <(norm $B $f) <(norm $N $g) | head -8; fail=1; fi ;;
  esac
done
for f in $(cd $N && find . -type f ! -name .qualmdp.lock | sort); do [ -f "$B/$f" ] || { echo "EXTRA in new: $f"; fail=1; }; done
echo "files compared: $(find . -type f ! -name .qualmdp.lock | wc -l); result: $([ $fail = 0 ] && echo IDENTICAL || echo DIFFERENT)"
