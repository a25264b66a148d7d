#!/bin/sh
# Amendment B1 (doc/validation.md): a scan point not `yes` after its first run
# (min_blocks 40, max_blocks 60), once more with min_blocks 80 and max_blocks
# 120; the first run goes to superseded/scan-90f630b-max60, its preparation is
# reused (in.prepare reads neither setting). Run after the point's first run
# (and the scan call that ran it) has ended; rerun to resume.
one() {  # POINT NR COHESION C TR RUNDIR
  extra=""; [ "$3" = 1 ] && extra="--set C=$4"
  old=results/campaign/superseded/scan-90f630b-max60
  if [ ! -d $old/$1 ]; then
    mkdir -p $old
    mv results/campaign/scan/$1 results/campaign/scan/$1.log $old/
    mkdir -p results/campaign/scan/$1/$6
    cp $old/$1/$6/prepared.restart results/campaign/scan/$1/$6/
  fi
  nice -n 10 /usr/bin/python3 results/campaign/chute-90f630b/sweep.py --preset validation --np 1 --Nr $2 --cohesion $3 \
    --out results/campaign/scan/$1 --set tangential_reduce=$5 --set coulomb=strict $extra \
    --plugin $PWD/results/campaign/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr \
    --set min_blocks=80 --set max_blocks=120 >> results/campaign/scan/$1.log 2>&1
}
one Nr100_C0_trno_strict 100.0 0 0 no S10_Nr100_coh0 &
one Nr100_C80000_trno_strict 100.0 1 80000 no S10_Nr100_coh1 &
wait
one Nr100_C20000_tryes_strict 100.0 1 20000 yes S10_Nr100_coh1
