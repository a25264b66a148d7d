#!/bin/sh
# Amendment F of doc/validation.md: the scan's C = 8e4 `tangential_reduce no`
# point (the study's C), `accelerating` at block 120 after B1, continued from
# where its production began (B4, b1_continue.py) with the same decks and
# settings, min_blocks 140 and max_blocks 360, into results/campaign/scanF;
# by F4, once more from where that continuation's production began if it
# ended `unbalanced` (min_blocks 20 later, max_blocks 360), into scanF2.
# Exploratory: the scan, R3 and the sweeps stand. Rerun to resume.
set -e
C=results/campaign
p=Nr100_C80000_trno_strict
run=S10_Nr100_coh1
verdict() {  # RUNDIR -> "steady flow_blocks"
  /usr/bin/python3 -c "import sys; sys.path.insert(0, 'examples/chute'); import aggregate
r = aggregate.analyze(sys.argv[1]); print(r['steady'], int(r['flow_blocks']))" "$1"
}
stage() {  # FROM_DIR TO_DIR MIN_BLOCKS
  mkdir -p $2
  if [ ! -d $2/$run ]; then
    /usr/bin/python3 doc/validation/campaign/b1_continue.py $1/$run $2/$run \
      --lmp "$PWD/build/lmp" --plugin "$PWD/$C/granlubeplugin-30a9684.so" --decks "$C/chute-90f630b"
  fi
  nice -n 10 /usr/bin/python3 $C/chute-90f630b/sweep.py --preset validation --np 1 --Nr 100 --cohesion 1 \
    --out $2 --set tangential_reduce=no --set coulomb=strict --set C=80000 \
    --plugin "$PWD/$C/granlubeplugin-30a9684.so" --lmp "$PWD/build/lmp" --table "$PWD/potentials/paper_table2.sjkr" \
    --set min_blocks=$3 --set max_blocks=360 >> $2.log 2>&1
  echo "RESUME_SCAN_F: $2: $(verdict $2/$run)"
}
stage $C/scan/$p $C/scanF/$p 140
set -- $(verdict $C/scanF/$p/$run)
if [ "$1" = unbalanced ]; then stage $C/scanF/$p $C/scanF2/$p $(($2 + 20)); fi
