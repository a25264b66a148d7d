#!/bin/sh
# Amendment B6a: six more preparations of the N_r = 0 cell with the sweep's
# decks and protocol (min_blocks 40, max_blocks 120, coulomb strict), seeds
# 101 ... 606, one at a time. Rerun to resume.
set -e
C=results/campaign
for seed in 101 202 303 404 505 606; do
  nice -n 10 /usr/bin/python3 $C/chute-90f630b-prep76596ce/sweep.py --preset validation --np 1 --Nr 0 --cohesion 0 \
    --out $C/seedsN0/seed$seed --set seed=$seed --set tangential_reduce=no --set coulomb=strict \
    --set min_blocks=40 --set max_blocks=120 --plugin $PWD/$C/granlubeplugin-30a9684.so --lmp $PWD/build/lmp \
    --table $PWD/potentials/paper_table2.sjkr >> $C/seedsN0.log 2>&1 || echo "RESUME_N0_SEEDS: seed $seed failed"
done
