#!/bin/sh
# Amendment B1 for C = 8e4, tangential_reduce no (accelerating after 60 blocks):
# once more with min_blocks 80 and max_blocks 120, its preparation reused.
set -e
p=Nr100_C80000_trno_strict
if [ ! -d results/campaign/superseded/scan-90f630b-max60/$p ]; then
  mv results/campaign/scan/$p results/campaign/scan/$p.log results/campaign/superseded/scan-90f630b-max60/
  mkdir -p results/campaign/scan/$p/S10_Nr100_coh1
  cp results/campaign/superseded/scan-90f630b-max60/$p/S10_Nr100_coh1/prepared.restart results/campaign/scan/$p/S10_Nr100_coh1/
fi
nice -n 10 /usr/bin/python3 results/campaign/chute-90f630b/sweep.py --preset validation --np 1 --Nr 100.0 --cohesion 1 \
  --out results/campaign/scan/$p --set tangential_reduce=no --set coulomb=strict --set C=80000 \
  --plugin $PWD/results/campaign/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr \
  --set min_blocks=80 --set max_blocks=120 >> results/campaign/scan/$p.log 2>&1
