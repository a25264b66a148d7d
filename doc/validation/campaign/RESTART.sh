#!/bin/sh
# After a session end: start each campaign script that still has work (its
# copy from this folder, under results/campaign/), in the background with a
# log of its own; a script that is running already is left alone.
#   sh doc/validation/campaign/RESTART.sh
set -e
C=results/campaign
mkdir -p $C
t=$(date +%m%d%H%M)
for name in RESUME_SWEEP RESUME_SWEEP_E; do
  if pgrep -f "sh $C/$name\$" > /dev/null; then echo "RESTART: $name is running"; continue; fi
  cp doc/validation/campaign/$name.sh $C/$name
  setsid nohup sh $C/$name > $C/$name.$t.out 2>&1 < /dev/null &
  echo "RESTART: started $name (log $C/$name.$t.out)"
done
