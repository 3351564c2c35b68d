#!/bin/bash
# Records what qualmdp.jar writes for a fixed set of command lines, so that two builds can be
# compared byte for byte (scripts/same-outputs-compare.sh). Usage (from the repository):
#   scripts/same-outputs-record.sh JAR OUTDIR
# Every output is written under one working folder and moved to OUTDIR at the end, so that the paths
# the files name are the same for both builds. Covers explore (ARFF, CSV), run (text, --json,
# --discount), learn (grid, --refine, --json, --no-grid), abstract (and both J48 pruning spellings),
# evaluate, act, figures, compare (with and without refinement), generate, every --help and the
# messages and exit codes of bad inputs.
set -u
JAR=$1; FINAL=$2; O=${TMPDIR:-/tmp}/qualmdp-same-outputs; rm -rf "$O" "$FINAL"; mkdir -p "$O"; cd "$(dirname "$0")/.."
q() { local name=$1; shift; java -jar $JAR "$@" >$O/$name.out 2>$O/$name.err; echo $? >$O/$name.rc; }
for c in "" explore abstract learn run act evaluate figures compare generate view; do q help-${c:-root} $c --help; done
q explore explore scenarios/one-goal.json --transitions 5000 --out $O/e.arff
q explore-csv explore scenarios/one-goal.json --transitions 500 --out $O/e.csv
q run run scenarios/one-goal.json --transitions 5000 --eval-episodes 200 --repeat 1 --out $O/run --quiet
q run-json run scenarios/one-goal.json --transitions 3000 --eval-episodes 100 --repeat 1 --out $O/runj --quiet --json
q learn learn --data $O/e.arff --out $O/learn --quiet
q learn-refine learn --data $O/e.arff --out $O/learnr --refine --quiet
q learn-json learn --data $O/e.arff --out $O/learnj --quiet --json --no-grid --j48-pruned
q learn-noisy learn --data $O/e.arff --out $O/learnn
q abstract abstract --data $O/e.arff --out $O/abs
q evaluate evaluate --model $O/learn/model.json scenarios/one-goal.json --eval-episodes 200 --quiet
q evaluate-run evaluate --model $O/run/model.json --eval-episodes 200 --quiet
q evaluate-json evaluate --model $O/learn/model.json scenarios/one-goal.json --eval-episodes 100 --quiet --json
q act-state act --model $O/learn/model.json --state x=1.2,y=3.4,boundX=none,boundY=none
q act-csv act --model $O/learn/model.json --states $O/e.csv
q act-out act --model $O/learn/model.json --states $O/e.csv --out $O/act.csv
q figures figures $O/learn --quiet
# bad inputs
q bad-gc-learn learn --data $O/e.arff --out $O/bad1 --grid-cell -1
q bad-gc-learn0 learn --data $O/e.arff --out $O/bad1 --grid-cell 0
q bad-gc-run run scenarios/one-goal.json --out $O/bad2 --grid-cell 0 --quiet
q bad-gc-runnan run scenarios/one-goal.json --out $O/bad2 --grid-cell NaN --quiet
q bad-gc-runinf run scenarios/one-goal.json --out $O/bad2 --grid-cell Infinity --quiet
q bad-gc-runneg run scenarios/one-goal.json --out $O/bad2 --grid-cell -0.5 --quiet
q bad-disc learn --data $O/e.arff --out $O/bad3 --discount 1.5
q bad-disc-run run scenarios/one-goal.json --out $O/bad3 --discount 1.5
q bad-explore-n explore scenarios/one-goal.json --transitions 0 --out $O/x.arff
q bad-explore-len explore scenarios/one-goal.json --episode-length 0 --out $O/x.arff
q bad-explore-exists explore scenarios/one-goal.json --transitions 10 --out $O/e.arff
q bad-learn-nodata learn --data $O/nope.arff --out $O/bad4
q bad-learn-refine-t1 learn --data $O/e.arff --out $O/bad5 --refine --reward-of t1
q bad-learn-score learn --data $O/e.arff --out $O/bad5 --score foo
q bad-learn-sweep learn --data $O/e.arff --out $O/bad5 --sweep foo
q bad-run-eps run scenarios/one-goal.json --out $O/bad6 --eval-episodes 0
q bad-run-trans run scenarios/one-goal.json --out $O/bad6 --transitions 0
q bad-run-repeat run scenarios/one-goal.json --out $O/bad6 --repeat 0
q bad-run-scn run scenarios/nope.json --out $O/bad6
q bad-run-foreign run scenarios/one-goal.json --out src --transitions 100
q bad-eval-model evaluate --model $O/nope.json
q bad-act-both act --model $O/learn/model.json
q bad-act-exists act --model $O/learn/model.json --states $O/e.csv --out $O/act.csv
q bad-act-state act --model $O/learn/model.json --state x=foo
q bad-fig figures $O/nope
q bad-abs-disc abstract --data $O/e.arff --out $O/bad7 --discretize foo
q bad-learn-gridbig learn --data $O/e.arff --out $O/bad8 --grid-cell 0.0001
q bad-run-refine run scenarios/one-goal.json --out $O/bad9 --refine nope
q bad-j48 learn --data $O/e.arff --out $O/bad10 --j48-min-leaf 0
q compare compare one-goal --seeds 1 --transitions 3000 --eval-episodes 100 --repeat 1 --no-refine --out $O/cmp --quiet
q compare-refine compare one-goal --seeds 2 --transitions 3000 --eval-episodes 100 --repeat 1 --out $O/cmpr --quiet --j48-pruned
q generate generate --seeds 1-2 --out $O/gen
q generate-again generate --seeds 1-2 --out $O/gen
q generate-force generate --seeds 1-2 --out $O/gen --force
q explore3 explore one-goal --transitions 3000 --out $O/e3.arff --quiet
q abstract-pruned abstract --data $O/e3.arff --out $O/absp --j48-pruned
q abstract-unpruned abstract --data $O/e3.arff --out $O/absu --no-j48-unpruned
q learn-steps learn --data $O/e3.arff --out $O/l --quiet --no-grid --grid-cell 0.25
q act-clip act --model $O/l/model.json --state x=-5,y=3.4,boundX=none,boundY=none --clip
q figures-cmp figures $O/cmp --quiet
q figures-foreign-noforce figures $O/foreign
mkdir -p $O/foreign2; cp $O/l/model.json $O/foreign2/; cp $O/l/grid-model.json $O/foreign2/ 2>/dev/null
q figures-foreign figures $O/foreign2 --quiet
q run-disc run one-goal --transitions 2000 --eval-episodes 50 --repeat 1 --discount 0.8 --out $O/rd --quiet --grid-cell 0.25
q evaluate-disc evaluate --model $O/rd/model.json --discount 0.85 --eval-episodes 50 --quiet
mv "$O" "$FINAL"
