# Sourced by scripts/bench-evolve and scripts/bench-mpi: how a benchmark times one `pdw evolve`.
# The GA's rate is taken between its first and its last generation's progress lines, over the
# evaluations of the generations in between (the 2nd to the last): the same window for one
# process, threads and MPI ranks, which leaves out the start-up (mpirun's is about half a second)
# and generation 0.  Not the sum of timing.csv: with ga.speculate the next generation's children
# are evaluated while the GA records and saves a generation, outside the generation times
# timing.csv holds.

# timed_evolve GENERATIONS OUT COMMAND...: runs COMMAND (a pdw evolve into OUT, with --generations
# GENERATIONS) and writes the first progress line's generation and the seconds from it to the
# last one into OUT.wall.
timed_evolve() {
  local gens=$1 out=$2 line first="" t_first="" t_last="" re='^gen ([0-9]+)/'
  shift 2
  while IFS= read -r line; do
    if [[ $line =~ $re ]]; then
      [[ -z $first ]] && first=${BASH_REMATCH[1]} && t_first=$(date +%s.%N)
      [[ $line == "gen $gens/$gens "* ]] && t_last=$(date +%s.%N)
    fi
  done < <("$@" 2>&1)
  [[ -n $t_last && $first != "$gens" ]] || { echo "$(basename "$0"): no two progress lines from the run into $out" >&2; exit 1; }
  awk -v g="$first" -v a="$t_first" -v b="$t_last" 'BEGIN { printf "%d %.4f\n", g, b - a }' > "$out.wall"
}

# rate OUT: "EVALUATIONS SECONDS" of the window timed_evolve timed.
rate() {
  local first secs evals
  read -r first secs < "$1.wall"
  evals=$(awk -F, -v first="$first" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "evaluations") c = i; next }
    $1 > first { s += $c } END { print s }' "$1/evolution.csv")
  echo "$evals $secs"
}
