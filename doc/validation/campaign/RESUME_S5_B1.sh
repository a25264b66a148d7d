#!/bin/sh
# Amendment B1 (with B4) for one point of the S = 5 scan that ended
# accelerating or unbalanced: moved to superseded/scanS5-first/, then run once
# more from where its production began (b1_continue.py) with min_blocks 20
# blocks after that start (at least 80) and max_blocks 120, the S = 5 plan's
# settings otherwise. Rerun to resume.
#   sh results/campaign/RESUME_S5_B1 Nr25_C40000_trno_strict
set -e
p=$1
C=results/campaign
first=$C/superseded/scanS5-first/$p
# Nr<N_r>_C<C>_tr<tangential_reduce>_strict
set -- $(echo "$p" | sed -n 's/^Nr\([0-9.]*\)_C\([0-9.e+]*\)_tr\([a-z]*\)_strict$/\1 \2 \3/p')
if [ $# -ne 3 ]; then echo "RESUME_S5_B1: $p is not an S = 5 scan point name"; exit 2; fi
nr=$1 c=$2 tr=$3
if [ "$c" = 0 ]; then coh=0; cset=""; else coh=1; cset="--set C=$c"; fi
run=S5_Nr${nr}_coh${coh}
if [ ! -d "$first" ]; then
  verdict=$(/usr/bin/python3 -c "import sys; sys.path.insert(0, 'examples/chute'); import aggregate
print(aggregate.analyze(sys.argv[1])['steady'])" "$C/scanS5/$p/$run")
  echo "RESUME_S5_B1: $p first run: $verdict"
  case $verdict in accelerating|unbalanced) ;; *) exit 0 ;; esac
  mkdir -p $C/superseded/scanS5-first
  mv "$C/scanS5/$p" "$C/scanS5/$p.log" "$C/superseded/scanS5-first/"
fi
start=$(/usr/bin/python3 -c "import sys; sys.path.insert(0, 'examples/chute'); import aggregate
print(int(aggregate.analyze(sys.argv[1])['flow_blocks']))" "$first/$run")
lo=$((start + 20)); if [ $lo -lt 80 ]; then lo=80; fi
if [ ! -d "$C/scanS5/$p/$run" ]; then
  /usr/bin/python3 doc/validation/campaign/b1_continue.py "$first/$run" "$C/scanS5/$p/$run" \
    --lmp "$PWD/build/lmp" --plugin "$PWD/$C/granlubeplugin-30a9684.so" --decks "$C/chute-90f630b"
fi
echo "RESUME_S5_B1: $p from block $start, min_blocks $lo, max_blocks 120"
nice -n 19 /usr/bin/python3 $C/chute-90f630b/sweep.py --preset validation --S 5 --np 1 --Nr "$nr" --cohesion $coh \
  --out "$C/scanS5/$p" --set tangential_reduce="$tr" --set coulomb=strict $cset --set dt=4e-5 --set seed=7241 \
  --plugin "$PWD/$C/granlubeplugin-30a9684.so" --lmp "$PWD/build/lmp" --table "$PWD/potentials/paper_table2.sjkr" \
  --set min_blocks=$lo --set max_blocks=120 >> "$C/scanS5/$p.log" 2>&1
