#!/bin/sh
# The S = 10 sweep (doc/validation.md: sweep rules, amendment B2) at the scan's
# choice: R3's (C, tangential_reduce) and R4's Coulomb semantics, both from
# main's regime_scan.py --collect (verdicts with amendment A1). Rerun to resume.
# Decks of 90f630b with in.prepare of 76596ce (amendment B5: N_r = 600 prepares), and
# from amendment D on the same with in.chute.common of 1d48c21 (-rainD).
set -e
# R3 and R4 judge the whole scan: wait until it is final (B1 reruns included)
until /usr/bin/python3 doc/validation/campaign/scan_final.py --liggghts; do sleep 300; done
map=$(/usr/bin/python3 examples/chute/regime_scan.py --collect --out results/campaign/scan)
echo "$map" | grep "^choice rule"
choice=$(echo "$map" | sed -n 's/^choice rule R3: Nr[0-9.]*_C\([0-9.e+]*\)_tr\([a-z]*\)_strict.*/\1 \2/p')
coulomb=$(echo "$map" | sed -n 's/^choice rule R4: .*the sweep uses coulomb \([a-z]*\)$/\1/p')
if [ -z "$choice" ] || [ -z "$coulomb" ]; then echo "RESUME_SWEEP: R3 or R4 not decided yet"; exit 1; fi
set -- $choice
echo "RESUME_SWEEP: C = $1, tangential_reduce $2, coulomb $coulomb"
C=results/campaign
common="--set C=$1 --set tangential_reduce=$2 --set coulomb=$coulomb --set seed=7241
  --plugin $PWD/$C/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr"
# once every point has its first run, the sweep calls would refuse the reruns' directories
if ! /usr/bin/python3 doc/validation/campaign/b1_sweep.py --first-pass-done; then
  # amendment D3: N_r = 0, 20 and 100 are done; N_r = 300 had started its flow and ends it with
  # the old decks (unless D2 has moved it aside), the rest runs with D1's decks
  old=""
  if [ ! -f $C/sweep/S10_Nr300_coh1/analysis.done ] && [ ! -d $C/superseded/sweep-braked/S10_Nr300_coh1 ]; then
    nice -n 10 /usr/bin/python3 $C/chute-90f630b-prep76596ce/sweep.py --preset validation --parallel 1 --np 1 \
      --Nr 300 --cohesion 1 --out $C/sweep --set min_blocks=40 --set max_blocks=120 $common &
    old=$!
  fi
  nice -n 10 /usr/bin/python3 $C/chute-90f630b-prep76596ce-rainD/sweep.py --preset validation --parallel 2 --np 1 \
    --Nr 600 --Nr-dry 100 300 600 --cohesion 1 0 --out $C/sweep --set min_blocks=40 --set max_blocks=120 $common
  if [ -n "$old" ]; then wait $old; fi
  # D2: the old decks' points that the rain zone braked, again with D1's decks
  /usr/bin/python3 doc/validation/campaign/d2_rerun.py -- --set min_blocks=40 --set max_blocks=120 $common
fi
# amendment B2's reruns of unbalanced points, from where their production began (B4)
/usr/bin/python3 doc/validation/campaign/b1_sweep.py \
  --set C=$1 --set tangential_reduce=$2 --set coulomb=$coulomb --set seed=7241 \
  --plugin $PWD/results/campaign/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr
# the verdicts of main's aggregate.py (amendment A1) and the findings of the sweep rules,
# with the realization spreads of amendments B6b and C (doc/validation/campaign/ensemble.py)
/usr/bin/python3 examples/chute/sweep.py --collect --out results/campaign/sweep --spread Qflux_mix=0.185 --spread h=0.026 \
  --spread u_mix=0.106 --spread u_bulk=0.106 --spread dv_bulk=0.168 --spread n_pp=0.266 --spread Z_p=0.279
