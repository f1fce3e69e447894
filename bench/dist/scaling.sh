#!/usr/bin/env bash
# Strong scaling of `rheo run --distributed` (docs/distributed.md): on each
# object, in rounds, one process with 1 and 2 threads (fast engine, its
# lattice path and its general path) and 2 MPI ranks with 1 thread each
# (each rank's piece runs the general path). Prints one CSV row per run:
# object,config,round,us_per_step, and keeps every log under OUT.
#   bench/dist/scaling.sh RHEO OUT [STEPS] [ROUNDS] [OBJECTS...]   (default lattice60x60x52)
set -euo pipefail
rheo=$1 out=$2 steps=${3:-200} rounds=${4:-3}
shift 4 2>/dev/null || shift $#
objects=${*:-lattice60x60x52}
here=$(cd "$(dirname "$0")" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
echo "object,config,round,us_per_step"
for object in $objects; do
  scen=$here/$object.toml
  for round in $(seq "$rounds"); do
    for config in 1p1t-lattice 1p2t-lattice 1p1t-general 1p2t-general 2r1t-general; do
      log=$out/$object-$config-$round.log
      case $config in
        1p1t-lattice) "$rheo" run "$scen" --engine fast --threads 1 --steps "$steps" --no-output > "$log" ;;
        1p2t-lattice) "$rheo" run "$scen" --engine fast --threads 2 --steps "$steps" --no-output > "$log" ;;
        1p1t-general) "$rheo" run "$scen" --engine fast --threads 1 --steps "$steps" --no-output --set fast.path='"general"' > "$log" ;;
        1p2t-general) "$rheo" run "$scen" --engine fast --threads 2 --steps "$steps" --no-output --set fast.path='"general"' > "$log" ;;
        2r1t-general) mpiexec -n 2 "$rheo" run "$scen" --engine fast --threads 1 --steps "$steps" --no-output \
                        --distributed --partition slab > "$log" ;;
      esac
      us=$(sed -n 's/.* steps\/s, \([0-9.e+]*\) us\/step).*/\1/p' "$log")
      echo "$object,$config,$round,$us"
    done
  done
done
