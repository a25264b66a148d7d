#!/bin/sh
# The S = 5 regime scan under the final protocol (doc/validation.md, "S = 5
# under the final protocol"): N_r = 25, C = 1e4, 2e4, 4e4 x tangential_reduce
# no, yes, coulomb strict, with N_r = 0 and dry N_r = 25; the frozen decks,
# min_blocks 40, max_blocks 120, seed 7241, dt 4e-5. One point at a time at
# nice 19, so that it takes only what the S = 10 runs leave. Rerun to resume.
set -e
C=results/campaign
run() {  # point-name Nr cohesion tangential_reduce [C]
  p=$1
  extra=""
  if [ -n "$5" ]; then extra="--set C=$5"; fi
  cmd="/usr/bin/python3 $PWD/$C/chute-90f630b/sweep.py --preset validation --S 5 --np 1 --Nr $2 --cohesion $3 --out $C/scanS5/$p --set tangential_reduce=$4 --set coulomb=strict $extra --set dt=4e-5 --set seed=7241 --set min_blocks=40 --set max_blocks=120 --plugin $PWD/$C/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr"
  mkdir -p $C/scanS5
  echo "# $cmd" >> $C/scanS5/$p.log
  nice -n 19 $cmd >> $C/scanS5/$p.log 2>&1 || echo "RESUME_S5_SCAN: $p failed (see $C/scanS5/$p.log)"
}
run Nr0_C0_trno_strict 0.0 0 no
run Nr25_C0_trno_strict 25.0 0 no
for tr in no yes; do
  for c in 10000 20000 40000; do
    run Nr25_C${c}_tr${tr}_strict 25.0 1 $tr $c
  done
done
/usr/bin/python3 examples/chute/regime_scan.py --collect --out $C/scanS5
