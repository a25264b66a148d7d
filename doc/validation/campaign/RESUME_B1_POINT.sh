#!/bin/sh
# Amendments B1 and B4 for one scan point of the frozen decks (cohesive or a
# reference), started beside
# RESUME: waits until the point's first run has finished, judges it with main's
# aggregate.py (amendment A1), and if it is accelerating or unbalanced runs it
# once more with min_blocks 80 and max_blocks 120, continued from where its
# first run entered production (B4: b1_continue.py). Rerun to resume.
#   sh results/campaign/RESUME_B1_POINT Nr100_C40000_tryes_strict
set -e
p=$1
C=results/campaign
first=$C/superseded/scan-90f630b-max60/$p
# Nr<N_r>_C<C>_tr<tangential_reduce>_<coulomb>
set -- $(echo "$p" | sed -n 's/^Nr\([0-9.]*\)_C\([0-9.e+]*\)_tr\([a-z]*\)_\([a-z]*\)$/\1 \2 \3 \4/p')
if [ $# -ne 4 ]; then echo "RESUME_B1_POINT: $p is not a scan point name"; exit 2; fi
nr=$1 c=$2 tr=$3 coulomb=$4
# a reference (C = 0) runs without cohesion, as regime_scan.py runs it
if [ "$c" = 0 ]; then coh=0; cset=""; else coh=1; cset="--set C=$c"; fi
run=S10_Nr${nr}_coh${coh}
if [ ! -d "$first" ]; then
  while [ ! -f "$C/scan/$p/results.csv" ]; do sleep 60; done
  verdict=$(/usr/bin/python3 -c "import sys; sys.path.insert(0, 'examples/chute'); import aggregate
print(aggregate.analyze(sys.argv[1])['steady'])" "$C/scan/$p/$run")
  echo "RESUME_B1_POINT: $p first run: $verdict"
  case $verdict in accelerating|unbalanced) ;; *) exit 0 ;; esac
  mv "$C/scan/$p" "$C/scan/$p.log" "$C/superseded/scan-90f630b-max60/"
fi
if [ ! -d "$C/scan/$p/$run" ]; then
  /usr/bin/python3 doc/validation/campaign/b1_continue.py "$first/$run" "$C/scan/$p/$run" \
    --lmp "$PWD/build/lmp" --plugin "$PWD/$C/granlubeplugin-30a9684.so" --decks "$C/chute-90f630b"
fi
nice -n 10 /usr/bin/python3 $C/chute-90f630b/sweep.py --preset validation --np 1 --Nr "$nr" --cohesion $coh \
  --out "$C/scan/$p" --set tangential_reduce="$tr" --set coulomb="$coulomb" $cset \
  --plugin "$PWD/$C/granlubeplugin-30a9684.so" --lmp "$PWD/build/lmp" --table "$PWD/potentials/paper_table2.sjkr" \
  --set min_blocks=80 --set max_blocks=120 >> "$C/scan/$p.log" 2>&1
