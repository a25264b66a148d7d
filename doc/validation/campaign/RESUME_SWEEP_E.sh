#!/bin/sh
# Amendment E of doc/validation.md: the S = 10 sweep once more at the C that
# coats (E1: C = 4e4), with the main sweep's tangential_reduce (yes), Coulomb
# semantics (strict), seed (7241) and rules (B2, B4, D1), cohesive N_r = 20,
# 100, 300, 600 only (E2: N_r = 0 and the dry points are the main sweep's).
# It started once the S = 5 sweep was complete (E5); since amendment G5 it
# runs beside the main sweep from the start, one point at a time, the
# cheapest first. Rerun to resume.
set -e
C=results/campaign
E=$C/sweepC4e4
# the same settings as the main sweep's but C (E1)
shared="--set tangential_reduce=yes --set coulomb=strict --set seed=7241
  --plugin $PWD/$C/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr"
common="--set C=4e4 $shared"
main_common="--set C=2e4 $shared"
mkdir -p $E
# the frozen decks, the plugin and the kept runs: RESUME_SWEEP's SETUP.sh
until [ -f $C/SETUP.done ]; do sleep 30; done
# the points whose first run has not finished (G4: not those restored from git), the cheapest
# first (G5); once every point has its first run, the sweep call would refuse the reruns' directories
last=
while points=$(/usr/bin/python3 doc/validation/campaign/b1_sweep.py --next --sweep sweepC4e4); do
  if [ "$points" = "$last" ]; then echo "RESUME_SWEEP_E: $points did not finish"; exit 1; fi
  last=$points
  # G7: before its N_r = 600 (about 10 hours), this lane takes the main sweep's B2 reruns that can
  # run now (N_r = 300's, 4 hours), so that the two lanes' work is about equal; the lock keeps
  # RESUME_SWEEP's own B2 call from running the same rerun beside it. b1_sweep.py stops (exit 1)
  # at the first main point whose first run has not finished.
  case " $points " in *" 600 "*)
    flock $C/b1_sweep.lock nice -n 10 /usr/bin/python3 doc/validation/campaign/b1_sweep.py $main_common || true ;;
  esac
  nice -n 10 /usr/bin/python3 $C/chute-90f630b-prep76596ce-rainD/sweep.py --preset validation --parallel 1 --np 1 \
    $points --out $E --set min_blocks=40 --set max_blocks=120 $common
done
# B2's reruns of unbalanced points and H's of accelerating ones, from where their production
# began (B4); the lock waits for RESUME_SWEEP if it runs one of them (H3)
flock $C/b1_sweepC4e4.lock /usr/bin/python3 doc/validation/campaign/b1_sweep.py --sweep sweepC4e4 $common
# the findings need N_r = 0 and the dry points: the main sweep's run directories (E2)
for p in S10_Nr0_coh1 S10_Nr100_coh0 S10_Nr300_coh0 S10_Nr600_coh0; do ln -sfn ../sweep/$p $E/$p; done
/usr/bin/python3 examples/chute/sweep.py --collect --out $E --Nr 0 20 100 300 600 --Nr-dry 100 300 600 \
  --spread Qflux_mix=0.185 --spread h=0.026 \
  --spread u_mix=0.106 --spread u_bulk=0.106 --spread dv_bulk=0.168 --spread n_pp=0.266 --spread Z_p=0.279
