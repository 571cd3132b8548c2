#!/usr/bin/env bash
# ctest driver of the CLI checks (tests/cli/CMakeLists.txt):  cli_test.sh ORBITANK_CLI VERSION
set -uo pipefail
cli=$1 version=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
fails=0
fail() { echo "FAILED: $*"; fails=$((fails + 1)); }
# expect_rc CODE CMD...: runs CMD (stdout+stderr to $tmp/last.log) and checks its exit code.
expect_rc() {
  local want=$1
  shift
  "$@" >"$tmp/last.log" 2>&1
  local rc=$?
  ((rc == want)) || { fail "'$*' exited $rc, expected $want"; sed 's/^/    /' "$tmp/last.log" | head -20; }
}
contains() { grep -qF -- "$2" "$1" || fail "$1 does not contain '$2'"; }
short=(--no-plots --quiet --set duration=0.3 --set thresholds.allow_unexecutable_motion=true)
# Summaries without wall times (they differ between any two runs).
strip_times() { grep -v '"wall_time\|"total_wall_time\|"compute_time' "$1"; }

# --- version, help, usage errors -------------------------------------------------------------
expect_rc 0 "$cli" --version
contains "$tmp/last.log" "orbitank $version"
expect_rc 0 "$cli" --help
for code in "0 " "1 " "2 " "3 " "130 " "143 "; do contains "$tmp/last.log" "  $code"; done
contains "$tmp/last.log" "Exit codes"
expect_rc 1 "$cli"                          # no subcommand (CLI11: 106)
expect_rc 1 "$cli" run --sett x=1           # unknown option (CLI11: 109)
expect_rc 1 "$cli" nonsense
expect_rc 1 "$cli" run --jobs 0
expect_rc 1 "$cli" run --jobs abc
expect_rc 1 "$cli" show                     # missing argument
expect_rc 1 "$cli" check nowhere.yaml
expect_rc 0 "$cli" run --help

# --- every exit code of --help holds (3, 130, 143: below) -------------------------------------
printf "name: hold_ok\nduration: 0.1\ntrajectory: {kind: hold}\nthresholds: {max_position_error: 0.01}\n" >ok.yaml
quiet=(--no-plots --quiet)
expect_rc 0 "$cli" check ok.yaml
expect_rc 0 "$cli" run ok.yaml -o rc0 "${quiet[@]}"
contains "$tmp/last.log" "PASS hold_ok"
expect_rc 2 "$cli" run ok.yaml -o rc2 "${quiet[@]}" --set thresholds.min_tank_energy=100
contains "$tmp/last.log" "threshold failed: min_tank_energy"
# Absurd values (docs/scenarios.md#bounds): refused by check and run before anything runs.
for set in plant.sensors.delay_ticks=100000 model.base_mass=1e-9; do
  expect_rc 1 "$cli" check ok.yaml --set $set
  contains "$tmp/last.log" "${set%%=*}: must"
  expect_rc 1 "$cli" run ok.yaml -o rc1 "${quiet[@]}" --set $set
  [[ ! -e rc1/hold_ok/summary.json ]] || fail "--set $set: a refused scenario ran"
done
# A campaign: 0 when its require is demonstrated, 2 when not, 1 for a bad spec.
printf "name: rc_campaign\nbase: ok.yaml\nruns: 2\n" >camp.yaml
expect_rc 2 "$cli" campaign camp.yaml -o camp2 "${quiet[@]}" --require 0.99@0.9
contains camp2/summary.md "NOT MET"
expect_rc 0 "$cli" campaign camp.yaml -o camp0 "${quiet[@]}" --require 0.5@0.5
printf "name: rc_campaign\nbase: ok.yaml\nruns: -2\n" >bad_camp.yaml
expect_rc 1 "$cli" campaign bad_camp.yaml -o camp1 "${quiet[@]}"

# --- names cannot leave --out ------------------------------------------------------------------
mkdir -p esc/out
printf "name: '..'\nduration: 0.3\n" >esc/up.yaml
expect_rc 1 "$cli" run esc/up.yaml -o esc/out "${short[@]}"
[[ ! -e esc/timeseries.csv && ! -e esc/summary.json ]] || fail "name '..' wrote outside --out"
printf "name: .\nduration: 0.3\n" >esc/dot.yaml
expect_rc 1 "$cli" run esc/dot.yaml -o esc/out "${short[@]}"

# --- one variant by name ---------------------------------------
expect_rc 2 "$cli" run step_response/all_4khz -o v "${short[@]}" || true
[[ -f v/step_response/all_4khz/summary.json ]] || fail "step_response/all_4khz did not run"
[[ ! -e v/step_response/multi_rate ]] || fail "step_response/all_4khz ran other variants"

# --- SIGTERM like SIGINT: exit 143, complete rows, a summary that says interrupted -----------
# (60 s simulated: the run is still going when the signal comes, however fast the machine)
long=(--no-plots --quiet --set duration=60)
for sig in INT TERM; do
  "$cli" run point_to_point/impedance "${long[@]}" -o sig_$sig >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 100); do [[ -s sig_$sig/point_to_point/impedance/timeseries.csv ]] && break; sleep 0.1; done
  sleep 0.5
  kill -$sig $pid
  wait $pid
  rc=$?
  want=$([[ $sig == INT ]] && echo 130 || echo 143)
  ((rc == want)) || fail "SIG$sig: exit $rc, expected $want"
  d=sig_$sig/point_to_point/impedance
  [[ -f $d/summary.json ]] || fail "SIG$sig: no summary.json"
  contains $d/summary.json '"status": "interrupted"'
  [[ $(tail -c1 $d/timeseries.csv | od -An -c | tr -d ' ') == '\n' ]] || fail "SIG$sig: last CSV row cut"
done

# --- a stale summary never sits next to a new run's output ------------------------------------
"$cli" run point_to_point/impedance -o stale "${short[@]}" >/dev/null 2>&1
d=stale/point_to_point/impedance
[[ -f $d/summary.json && -f stale/summary.json ]] || fail "no summaries after a run"
"$cli" run point_to_point/impedance "${long[@]}" -o stale >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [[ ! -e $d/summary.json ]] && break; sleep 0.05; done
sleep 0.3
kill -KILL $pid
wait $pid 2>/dev/null
[[ ! -e $d/summary.json ]] || fail "SIGKILL left the old run's summary.json next to the new CSV"
[[ ! -e stale/summary.json ]] || fail "SIGKILL left the old report's summary.json"

# --- a refused write fails the run (file-size limit as a full disk) ----------------------------
# (every tick logged: a log larger than the limit)
(ulimit -f 100; exec "$cli" run point_to_point/impedance -o full --full-log "${short[@]}") >full.log 2>&1
rc=$?
((rc == 3)) || { fail "file-size limit: exit $rc, expected 3"; head -5 full.log; }
grep -q "cannot write" full.log || fail "file-size limit: no 'cannot write' message"
! grep -q "PASS" full.log || fail "file-size limit: a run reported PASS"

# --- the compact default log (25 Hz) and --full-log (every 4 kHz tick), each with its units -----
"$cli" run point_to_point/impedance -o rate "${short[@]}" >/dev/null 2>&1
"$cli" run point_to_point/impedance -o rate_full --full-log "${short[@]}" >/dev/null 2>&1
d=point_to_point/impedance
(($(wc -l <rate/$d/timeseries.csv) == 10)) || fail "default log: not 9 rows (0, 0.04, ..., 0.28, 0.3) + header for 0.3 s"
(($(wc -l <rate_full/$d/timeseries.csv) == 1202)) || fail "--full-log: not 1201 rows + header"
(($(wc -l <rate/$d/timeseries_units.csv) == $(head -1 rate/$d/timeseries.csv | tr ',' '\n' | wc -l) + 1)) ||
  fail "timeseries_units.csv does not list every column"

# The output budget of one built-in run (docs/results.md#output-size): point_to_point/impedance,
# 7 s at 25 Hz, 176 rows; its log at most 320 kB (286 kB measured), the folder without PNGs
# 450 kB (395 kB: log, replay data, plot script, summaries).
"$cli" run point_to_point/impedance -o budget --no-plots --quiet >/dev/null 2>&1
d=budget/point_to_point/impedance
(($(wc -l <$d/timeseries.csv) == 177)) || fail "budget: $(wc -l <$d/timeseries.csv) lines, not 176 rows + header"
(($(stat -c %s $d/timeseries.csv) <= 320000)) || fail "budget: timeseries.csv $(stat -c %s $d/timeseries.csv) bytes > 320 kB"
(($(du -sb $d | cut -f1) <= 450000)) || fail "budget: the run's folder $(du -sb $d | cut -f1) bytes > 450 kB"

# --- --jobs: the same summaries and the same output order as one job ---------------------------
runs=(step_response/multi_rate step_response/all_4khz point_to_point/impedance tank_depletion)
"$cli" run "${runs[@]}" -o j1 --jobs 1 --no-plots --set duration=0.3 --set thresholds.allow_unexecutable_motion=true >j1.log 2>j1.err
rc1=$?
! ls j1/step_response/compare_*.png >/dev/null 2>&1 || fail "--no-plots drew the variant overlays"
"$cli" run "${runs[@]}" -o j2 --jobs 3 --no-plots --set duration=0.3 --set thresholds.allow_unexecutable_motion=true >j2.log 2>j2.err
rc2=$?
((rc1 == rc2)) || fail "--jobs 1 exited $rc1, --jobs 3 $rc2"
for f in $(cd j1 && find . -mindepth 2 -name summary.json | sort); do
  diff <(strip_times j1/$f) <(strip_times j2/$f) >/dev/null || fail "--jobs 3 changed $f"
done
[[ $(cd j1 && find . -name summary.json | wc -l) -eq $(cd j2 && find . -name summary.json | wc -l) ]] ||
  fail "--jobs 3 wrote a different number of summaries"
order() { grep -o '^  \(PASS\|FAIL\|STOP\) [^ ]*' "$1"; }
diff <(order j1.log) <(order j2.log) >/dev/null || fail "--jobs 3 changed the order of the summary"
diff <(grep -o '^\[[0-9]*/[0-9]*\] [^ ]*' j1.err) <(grep -o '^\[[0-9]*/[0-9]*\] [^ ]*' j2.err) >/dev/null ||
  fail "--jobs 3 changed the order of the run lines"

if ((fails > 0)); then
  echo "$fails check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
