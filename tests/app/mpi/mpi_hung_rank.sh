#!/usr/bin/env bash
# A worker rank stopped (kill -STOP) mid-run, alive but silent (issue 26, probe 10: rank 0 polled
# forever): with PDW_MPI_RANK_TIMEOUT=2 the job ends within seconds, rank 0's error names the rank
# and the checkpoint, and the checkpoint resumes (on 1 process) into the uninterrupted run.
#   mpi_hung_rank.sh PDW SOURCE WORK MPIRUN...
source "$(dirname "$0")/mpi_test_support.sh" "$@"

long=(--config "$tiny" --population 8 --generations 40)
"$pdw" evolve "${long[@]}" --out "$work/uninterrupted" > /dev/null 2> "$work/stderr.txt"
PDW_MPI_RANK_TIMEOUT=2 "${mpirun[@]}" -n 2 "$pdw" evolve "${long[@]}" --out "$work/hung" > /dev/null 2> "$work/hung.txt" &
launcher=$!
rank1=$(rank_of_run "$launcher" "$work/hung")
[[ -n $rank1 ]] || fail "rank 1 of the run to stop was not found"
kill -STOP "$rank1"
stopped=$SECONDS
# The job must end by itself: 60 s is 30 timeouts; without the timeout it never ends.
for _ in $(seq 1200); do kill -0 "$launcher" 2> /dev/null || break; sleep 0.05; done
if kill -0 "$launcher" 2> /dev/null; then
  kill -9 "$rank1" 2> /dev/null || true
  kill "$launcher" 2> /dev/null || true
  fail "the job went on for 60 s after rank 1 was stopped"
fi
if wait "$launcher"; then fail "the job with a stopped rank exited 0"; fi
took=$((SECONDS - stopped))
kill -9 "$rank1" 2> /dev/null || true  # should mpirun have left it stopped
grep -Eq "pdw: error: MPI rank 1 has not answered (job [0-9]+ of its batch|a guess of the next batch it was given) in [0-9.]* s \\(the rank timeout is 2 s\\): it is stopped, hung or far too slow, so the job ends; $work/hung holds the checkpoint of the last completed generation: continue with the same command and --resume" "$work/hung.txt" ||
  { cat "$work/hung.txt" >&2; fail "rank 0 did not name the silent rank and the checkpoint"; }
at=$(($(wc -l < "$work/hung/evolution.csv") - 2))
((at < 40)) || fail "the run with a stopped rank finished all 40 generations"
"$pdw" evolve "${long[@]}" --resume --out "$work/hung" > /dev/null 2>> "$work/stderr.txt"
diff -r -q -x timing.csv -x .pdw.lock "$work/uninterrupted" "$work/hung" || fail "the resumed run differs from the uninterrupted one"
echo "ok: rank 1 stopped after generation $at; the job ended ${took} s later naming it; resumed into the uninterrupted run"
