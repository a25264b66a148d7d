#!/bin/sh
# After RESUME (the strict scan): C = 2e4 again, then the coulomb liggghts points at the point the
# choice rule picks (R3, verdicts by amendment A1: main's regime_scan --collect),
# at C = 1e4, and their own N_r = 0 and dry references. Rerun to resume.
set -e
scan="nice -n 10 /usr/bin/python3 results/campaign/chute-90f630b/regime_scan.py --parallel 2 --out results/campaign/scan --plugin $PWD/results/campaign/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr --set min_blocks=40"
# C = 2e4, tangential_reduce no again under min_blocks 40 (its min_blocks 8 run is superseded)
$scan --C 2e4 --tangential-reduce no
# R3 judges the whole strict scan: wait until every point is final (B1 reruns included)
until /usr/bin/python3 doc/validation/campaign/scan_final.py; do sleep 300; done
choice=$(/usr/bin/python3 examples/chute/regime_scan.py --collect --out results/campaign/scan |
         sed -n 's/^choice rule R3: Nr[0-9.]*_C\([0-9.e+]*\)_tr\([a-z]*\)_strict.*/\1 \2/p')
if [ -z "$choice" ]; then echo "RESUME_LIGGGHTS: the strict scan chose no point"; exit 1; fi
set -- $choice
echo "RESUME_LIGGGHTS: chosen C = $1, tangential_reduce $2"
$scan --coulomb liggghts --C 1e4 $1 --tangential-reduce $2
# the frozen regime_scan writes window-only verdicts: the map again with amendment A1
/usr/bin/python3 examples/chute/regime_scan.py --collect --out results/campaign/scan
