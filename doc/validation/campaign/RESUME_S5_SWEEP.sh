#!/bin/sh
# The S = 5 sweep (doc/validation.md, "S = 5 under the final protocol") at
# R3's (C, tangential_reduce) of the S = 5 scan, coulomb strict (R4 is not
# repeated at S = 5), once that scan is final. Settings as the S = 10 sweep's
# (B2, B4, B5, B6b, D) with dt 4e-5 and seed 4928459 (the S = 5 scan ran 7241).
# One point at a time at nice 19, so that it takes only what the S = 10 runs
# leave. Rerun to resume.
set -e
C=results/campaign
until /usr/bin/python3 doc/validation/campaign/scan_final.py --S 5; do sleep 300; done
map=$(/usr/bin/python3 examples/chute/regime_scan.py --collect --out $C/scanS5)
echo "$map" | grep "^choice rule R3"
choice=$(echo "$map" | sed -n 's/^choice rule R3: Nr[0-9.]*_C\([0-9.e+]*\)_tr\([a-z]*\)_strict.*/\1 \2/p')
if [ -z "$choice" ]; then echo "RESUME_S5_SWEEP: the S = 5 scan chose no point"; exit 1; fi
set -- $choice
echo "RESUME_S5_SWEEP: C = $1, tangential_reduce $2, coulomb strict"
args="--S 5 --set dt=4e-5 --set C=$1 --set tangential_reduce=$2 --set coulomb=strict --set seed=4928459
  --plugin $PWD/$C/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr"
# once every point has its first run, the sweep calls would refuse the reruns' directories
if ! /usr/bin/python3 doc/validation/campaign/b1_sweep.py --first-pass-done --S 5; then
  # amendment D: N_r = 0-50 (old decks) stand by D2; N_r = 100 (braked) and 200 (its old-decks
  # flow dropped, D3) run again with D1's decks from their preparations
  nice -n 19 /usr/bin/python3 doc/validation/campaign/d2_rerun.py --restart S5_Nr200_coh1 -- \
    --set min_blocks=40 --set max_blocks=120 $args
  # D3: the dry points with D1's decks
  nice -n 19 /usr/bin/python3 $C/chute-90f630b-prep76596ce-rainD/sweep.py --preset validation --parallel 1 --np 1 \
    --Nr-dry 25 100 200 --cohesion 0 --out $C/sweepS5 --set min_blocks=40 --set max_blocks=120 $args
fi
# amendment B2's reruns of unbalanced points, from where their production began (B4)
nice -n 19 /usr/bin/python3 doc/validation/campaign/b1_sweep.py $args
/usr/bin/python3 examples/chute/sweep.py --collect --out $C/sweepS5 --spread Qflux_mix=0.185 --spread h=0.026 \
  --spread u_mix=0.106 --spread u_bulk=0.106 --spread dv_bulk=0.168 --spread n_pp=0.266 --spread Z_p=0.279
