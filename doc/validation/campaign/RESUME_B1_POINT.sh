#!/bin/sh
# Amendments B1 and B4 for one scan point of the frozen decks, started beside
# RESUME: waits until the point's first run has finished, judges it with main's
# aggregate.py (amendment A1), and if it is accelerating or unbalanced runs it
# once more with min_blocks 80 and max_blocks 120, continued from where its
# first run entered production (B4: b1_continue.py). Rerun to resume.
#   sh results/campaign/RESUME_B1_POINT Nr100_C40000_tryes_strict
set -e
p=$1
C=results/campaign
first=$C/superseded/scan-90f630b-max60/$p
c=$(echo "$p" | sed -n 's/^Nr[0-9.]*_C\([0-9.e+]*\)_tr\([a-z]*\)_\([a-z]*\)$/\1/p')
tr=$(echo "$p" | sed -n 's/^Nr[0-9.]*_C\([0-9.e+]*\)_tr\([a-z]*\)_\([a-z]*\)$/\2/p')
coulomb=$(echo "$p" | sed -n 's/^Nr[0-9.]*_C\([0-9.e+]*\)_tr\([a-z]*\)_\([a-z]*\)$/\3/p')
nr=$(echo "$p" | sed -n 's/^Nr\([0-9.]*\)_.*/\1/p')
if [ -z "$c" ] || [ "$c" = 0 ]; then echo "RESUME_B1_POINT: $p is not a cohesive scan point"; exit 2; fi
if [ ! -d "$first" ]; then
  while [ ! -f "$C/scan/$p/results.csv" ]; do sleep 60; done
  verdict=$(/usr/bin/python3 -c "import sys; sys.path.insert(0, 'examples/chute'); import aggregate
print(aggregate.analyze(sys.argv[1])['steady'])" "$C/scan/$p/S10_Nr${nr}_coh1")
  echo "RESUME_B1_POINT: $p first run: $verdict"
  case $verdict in accelerating|unbalanced) ;; *) exit 0 ;; esac
  mv "$C/scan/$p" "$C/scan/$p.log" "$C/superseded/scan-90f630b-max60/"
fi
if [ ! -d "$C/scan/$p/S10_Nr${nr}_coh1" ]; then
  /usr/bin/python3 doc/validation/campaign/b1_continue.py "$first/S10_Nr${nr}_coh1" "$C/scan/$p/S10_Nr${nr}_coh1" \
    --lmp "$PWD/build/lmp" --plugin "$PWD/$C/granlubeplugin-30a9684.so" --decks "$C/chute-90f630b"
fi
nice -n 10 /usr/bin/python3 $C/chute-90f630b/sweep.py --preset validation --np 1 --Nr "$nr" --cohesion 1 \
  --out "$C/scan/$p" --set tangential_reduce="$tr" --set coulomb="$coulomb" --set C="$c" \
  --plugin "$PWD/$C/granlubeplugin-30a9684.so" --lmp "$PWD/build/lmp" --table "$PWD/potentials/paper_table2.sjkr" \
  --set min_blocks=80 --set max_blocks=120 >> "$C/scan/$p.log" 2>&1
