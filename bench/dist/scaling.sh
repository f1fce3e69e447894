#!/usr/bin/env bash
# Strong scaling of `rheo run --distributed` (docs/distributed.md): on each
# object, in rounds, one process with 1 and 2 threads (fast engine, its
# lattice path and its general path) and 2 MPI ranks with 1 thread each
# (each rank's piece runs the general path, its core while the ghost words
# fly). With BEFORE=path/to/an/older/rheo in the environment, the same 2-rank
# run of that binary too (config 2r1t-before: to compare the exchange's wait
# before and after a change, side by side). Prints one CSV row per run:
#   object,config,round,us_per_step,load1,rank,compute_us,overlapped_us,wait_us,check_us,bytes_per_step
# (the rank columns once per rank of a 2-rank run, empty for one process;
# load1 = the 1-minute load average before the run), and keeps every log under OUT.
#   bench/dist/scaling.sh RHEO OUT [STEPS] [ROUNDS] [OBJECTS...]   (default lattice60x60x52)
# CONFIGS="1p2t-lattice 2r1t-general" in the environment runs only those;
# MPIEXEC_ARGS="--bind-to none" passes options to mpiexec (Open MPI binds each of
# 2 ranks to a core by default; on a shared machine that core may be the busy one).
set -euo pipefail
rheo=$1 out=$2 steps=${3:-200} rounds=${4:-3}
shift 4 2>/dev/null || shift $#
objects=${*:-lattice60x60x52}
configs=${CONFIGS:-1p1t-lattice 1p2t-lattice 1p1t-general 1p2t-general 2r1t-general}
[ -n "${BEFORE:-}" ] && configs="$configs 2r1t-before"
here=$(cd "$(dirname "$0")" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
echo "object,config,round,us_per_step,load1,rank,compute_us,overlapped_us,wait_us,check_us,bytes_per_step"
for object in $objects; do
  scen=$here/$object.toml
  for round in $(seq "$rounds"); do
    for config in $configs; do
      log=$out/$object-$config-$round.log
      load=$(cut -d' ' -f1 /proc/loadavg)
      uptime >> "$out/uptime.log"
      fast=(run "$scen" --engine fast --steps "$steps" --no-output)
      case $config in
        1p1t-lattice) "$rheo" "${fast[@]}" --threads 1 > "$log" ;;
        1p2t-lattice) "$rheo" "${fast[@]}" --threads 2 > "$log" ;;
        1p1t-general) "$rheo" "${fast[@]}" --threads 1 --set fast.path='"general"' > "$log" ;;
        1p2t-general) "$rheo" "${fast[@]}" --threads 2 --set fast.path='"general"' > "$log" ;;
        2r1t-general) mpiexec ${MPIEXEC_ARGS:-} -n 2 "$rheo" "${fast[@]}" --threads 1 --distributed --partition slab --mpi-timeout 600 > "$log" ;;
        2r1t-before) mpiexec ${MPIEXEC_ARGS:-} -n 2 "$BEFORE" "${fast[@]}" --threads 1 --distributed --partition slab --mpi-timeout 600 > "$log" ;;
      esac
      us=$(sed -n 's/.* steps\/s, \([0-9.e+]*\) us\/step).*/\1/p' "$log")
      ranks=$(sed -n 's/^distributed: rank \([0-9]*\): .*, \([0-9]*\) bytes sent per step, \([0-9.e+]*\) us\/step computing\( (\([0-9.e+]*\) of it[^)]*)\)\{0,1\}, \([0-9.e+]*\) us\/step waiting for ghosts, \([0-9.e+]*\) us\/step in the blow-up check/\1,\3,\5,\6,\7,\2/p' "$log")
      if [ -z "$ranks" ]; then echo "$object,$config,$round,$us,$load,,,,,,"; fi
      for r in $ranks; do echo "$object,$config,$round,$us,$load,$r"; done
    done
  done
done
