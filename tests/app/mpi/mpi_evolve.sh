#!/usr/bin/env bash
# `mpirun -n 2 pdw evolve` against one process on the same config and seed: every file but the wall
# times byte for byte; --resume across rank counts; a killed rank; more ranks than individuals.
#   mpi_evolve.sh PDW SOURCE WORK MPIRUN...
source "$(dirname "$0")/mpi_test_support.sh" "$@"

# Every file two run folders hold, compared byte for byte (timing.csv holds wall times).
same_files() {
  diff -r -q -x timing.csv -x .pdw.lock "$1" "$2" > "$work/diff.txt" || { cat "$work/diff.txt" >&2; fail "$1 and $2 differ"; }
  local n && n=$(find "$1" -type f ! -name timing.csv | wc -l)
  ((n >= 5)) || fail "$1 holds only $n files"
  echo "ok: $1 = $2 ($n files)"
}

evolve() { "$pdw" evolve --config "$tiny" --population 8 "$@" > /dev/null 2>> "$work/stderr.txt"; }
ranks2() { "${mpirun[@]}" -n 2 "$pdw" evolve --config "$tiny" --population 8 "$@" > /dev/null 2>> "$work/stderr.txt"; }

# 1. Byte identity: a plain run, and a curriculum with the final step (several problems in turn).
evolve --generations 4 --out "$work/one"
ranks2 --generations 4 --out "$work/two"
same_files "$work/one" "$work/two"
"$pdw" evolve --config "$source/tests/app/mpi/curriculum.toml" --out "$work/cur-one" > /dev/null 2>> "$work/stderr.txt"
"${mpirun[@]}" -n 2 "$pdw" evolve --config "$source/tests/app/mpi/curriculum.toml" --out "$work/cur-two" > /dev/null 2>> "$work/stderr.txt"
same_files "$work/cur-one" "$work/cur-two"

# 2. --resume with another rank count: 1 process then 2 ranks, and 2 ranks then 1 process.
evolve --generations 2 --out "$work/one-then-two"
ranks2 --generations 4 --resume --out "$work/one-then-two"
same_files "$work/one" "$work/one-then-two"
ranks2 --generations 2 --out "$work/two-then-one"
evolve --generations 4 --resume --out "$work/two-then-one"
same_files "$work/one" "$work/two-then-one"

# 3. More ranks than individuals: an error naming both, before anything runs.
if "${mpirun[@]}" -n 3 "$pdw" evolve --config "$tiny" --population 2 --out "$work/too-many" > /dev/null 2> "$work/too-many.txt"; then
  fail "3 ranks for 2 individuals ran"
fi
grep -q "pdw: error: mpirun -n 3: more MPI ranks than the 2 individuals of a generation" "$work/too-many.txt" ||
  { cat "$work/too-many.txt" >&2; fail "no clear error for 3 ranks and 2 individuals"; }
[[ ! -e $work/too-many ]] || fail "3 ranks for 2 individuals made $work/too-many"
echo "ok: 3 ranks for 2 individuals: $(grep -o 'more MPI ranks.*' "$work/too-many.txt")"

# 3b. A command that does not use MPI ranks, under mpirun -n 2: refused before it runs, not run on
# rank 0 while rank 1 waits; on 1 rank it runs.
walker=$source/assets/walkers/slope0.1-push.json
set +e
"${mpirun[@]}" -n 2 "$pdw" analyse "$walker" --steps 20 --out "$work/analyse-two" > /dev/null 2> "$work/analyse-two.txt"
status=$?
set -e
((status != 0)) || fail "pdw analyse ran under mpirun -n 2"
grep -q "pdw: error: mpirun -n 2: pdw analyse does not use MPI ranks (only pdw evolve and pdw run share their evaluations over them), so 1 rank would only wait" "$work/analyse-two.txt" ||
  { cat "$work/analyse-two.txt" >&2; fail "no clear error for pdw analyse under mpirun -n 2"; }
[[ ! -e $work/analyse-two ]] || fail "pdw analyse under mpirun -n 2 made $work/analyse-two"
"${mpirun[@]}" -n 1 "$pdw" analyse "$walker" --steps 20 --out "$work/analyse-one" > /dev/null 2>> "$work/stderr.txt"
[[ -s $work/analyse-one/gait.json ]] || fail "pdw analyse under mpirun -n 1 wrote no gait.json"
echo "ok: pdw analyse under mpirun -n 2 refused, under -n 1 run"

# 4. A worker rank killed mid-run: the job ends with an error naming the rank and the checkpoint,
# and the checkpoint resumes (on 1 process) into the uninterrupted run.
long=(--config "$tiny" --population 8 --generations 40)
"$pdw" evolve "${long[@]}" --out "$work/uninterrupted" > /dev/null 2>> "$work/stderr.txt"
"${mpirun[@]}" -n 2 "$pdw" evolve "${long[@]}" --out "$work/killed" > /dev/null 2> "$work/killed.txt" &
launcher=$!
rank1=$(rank_of_run "$launcher" "$work/killed")
[[ -n $rank1 ]] || fail "rank 1 of the run to kill was not found"
kill -9 "$rank1"
if wait "$launcher"; then fail "the run went on after rank 1 was killed"; fi
grep -q "rank 1 .*exited on signal 9" "$work/killed.txt" || { cat "$work/killed.txt" >&2; fail "mpirun did not name the killed rank"; }
grep -q "pdw: the MPI job is being ended (a rank died, or mpirun was interrupted); $work/killed holds the checkpoint of the last completed generation: continue with the same command and --resume," "$work/killed.txt" ||
  { cat "$work/killed.txt" >&2; fail "pdw did not name the checkpoint"; }
at=$(($(wc -l < "$work/killed/evolution.csv") - 2))
((at < 40)) || fail "the killed run finished all 40 generations"
"$pdw" evolve "${long[@]}" --resume --out "$work/killed" > /dev/null 2>> "$work/stderr.txt"
same_files "$work/uninterrupted" "$work/killed"
echo "ok: rank 1 killed after generation $at; resumed on 1 process into the uninterrupted run"
