# Sourced by the MPI scripts with their arguments PDW SOURCE WORK MPIRUN...: sets pdw, source,
# work (emptied), mpirun (an array), tiny (the tiny config); fail MESSAGE; and rank_of_run
# LAUNCHER DIR, which prints the pid of rank 1 of the mpirun LAUNCHER once it exists and
# DIR/evolution.csv holds generation 2 (up to 30 s), or nothing.
set -euo pipefail
pdw=$1 source=$2 work=$3 && shift 3
mpirun=("$@")
tiny=$source/tests/app/tiny.toml
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAILED: $*" >&2; exit 1; }

rank_of_run() {
  local launcher=$1 dir=$2 rank1="" p
  for _ in $(seq 600); do
    for p in $(pgrep -P "$launcher" 2> /dev/null); do
      tr '\0' '\n' < "/proc/$p/environ" 2> /dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && rank1=$p
    done
    [[ -n $rank1 && -f $dir/evolution.csv ]] && (($(wc -l < "$dir/evolution.csv") > 3)) && break
    sleep 0.05
  done
  echo "$rank1"
}
