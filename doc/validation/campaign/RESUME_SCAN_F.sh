#!/bin/sh
# Amendment F of doc/validation.md: the scan's C = 8e4 `tangential_reduce no`
# point (the study's C), `accelerating` at block 120 after B1, continued from
# where its production began (B4, b1_continue.py) with the same decks and
# settings, min_blocks 140 and max_blocks 360, into results/campaign/scanF.
# Exploratory: the scan, R3 and the sweeps stand. Rerun to resume.
set -e
C=results/campaign
p=Nr100_C80000_trno_strict
run=S10_Nr100_coh1
mkdir -p $C/scanF/$p
if [ ! -d $C/scanF/$p/$run ]; then
  /usr/bin/python3 doc/validation/campaign/b1_continue.py $C/scan/$p/$run $C/scanF/$p/$run \
    --lmp "$PWD/build/lmp" --plugin "$PWD/$C/granlubeplugin-30a9684.so" --decks "$C/chute-90f630b"
fi
nice -n 10 /usr/bin/python3 $C/chute-90f630b/sweep.py --preset validation --np 1 --Nr 100 --cohesion 1 \
  --out $C/scanF/$p --set tangential_reduce=no --set coulomb=strict --set C=80000 \
  --plugin "$PWD/$C/granlubeplugin-30a9684.so" --lmp "$PWD/build/lmp" --table "$PWD/potentials/paper_table2.sjkr" \
  --set min_blocks=140 --set max_blocks=360 >> $C/scanF/$p.log 2>&1
/usr/bin/python3 -c "import sys; sys.path.insert(0, 'examples/chute'); import aggregate
r = aggregate.analyze(sys.argv[1]); print('RESUME_SCAN_F:', r['steady'], r['flow_blocks'], r['Qflux_mix'], r['Qflux_mix_err'])" \
  $C/scanF/$p/$run
