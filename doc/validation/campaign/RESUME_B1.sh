#!/bin/sh
# Amendment B1 (doc/validation.md): scan points not `yes` after 60 blocks, once more with min_blocks 80 and max_blocks 120 (its preparation reused: in.prepare reads neither).
# Rerun to resume. Each point: the frozen sweep.py with the scan's settings.
one() {  # POINT NR COHESION C TR
  extra=""; [ "$3" = 1 ] && extra="--set C=$4"
  nice -n 10 /usr/bin/python3 results/campaign/chute-90f630b/sweep.py --preset validation --np 1 --Nr $2 --cohesion $3 \
    --out results/campaign/scan/$1 --set tangential_reduce=$5 --set coulomb=strict $extra \
    --plugin $PWD/results/campaign/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr \
    --set min_blocks=80 --set max_blocks=120 >> results/campaign/scan/$1.log 2>&1
}
one Nr100_C0_trno_strict 100.0 0 0 no
