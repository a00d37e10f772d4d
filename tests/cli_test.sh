#!/usr/bin/env bash
# End-to-end checks of the slipstream command: outputs, and bad input giving one line on stderr
# and exit code 2. Usage: cli_test.sh PATH/TO/slipstream SOURCE_DIR
set -u
bin=$1
src=$2
shared="$src/../shared/data"
# shellcheck source=tests/test_lib.sh
source "$(dirname "$0")/test_lib.sh"

# Main job: the built-in IMS track.
if "$bin" track info --json >"$tmp/info.json" && grep -q '"lapLength": 407' "$tmp/info.json" &&
   grep -q '"bankingMax": 0.159' "$tmp/info.json"; then ok; else bad "track info --json: $(cat "$tmp/info.json")"; fi
# The map's elevation and banking as measured from its node heights (IMS: 9.25 deg at the most).
if "$bin" track info --surface-smoothing 0 --json | grep -q '"bankingMax": 0.161'; then ok
else bad "track info --surface-smoothing 0"; fi
expect_error "--surface-smoothing: Value -1 not in range" track info --surface-smoothing -1
if "$bin" track info | grep -q "counter-clockwise"; then ok; else bad "track info table"; fi
if "$bin" track info --track "$shared/tracks/tracks/Spa.csv" --json | grep -q '"points": 7001'; then ok; else bad "Spa"; fi

# Export and read back.
if "$bin" track export --out "$tmp/ims.csv" 2>/dev/null && "$bin" track info --track "$tmp/ims.csv" --json |
   grep -q '"lapLength": 407'; then ok; else bad "export round trip"; fi
if "$bin" track export --format profile --out "$tmp/p.csv" 2>/dev/null && head -1 "$tmp/p.csv" | grep -q "^# s_m,x_m,y_m,psi_rad,kappa_radpm"; then ok; else bad "profile export"; fi

# --help explains every command.
for cmd in "" "track" "track info" "track export" "bench"; do
  # shellcheck disable=SC2086
  if "$bin" $cmd --help | grep -q "Options:"; then ok; else bad "--help for '$cmd'"; fi
done

# Bench runs, lists, and reports a ratio against its baseline.
if "$bin" bench --list | grep -q "track/frenet/hinted"; then ok; else bad "bench --list"; fi
if "$bin" bench track/frenet --json --repetitions 3 --min-time 0.01 >"$tmp/b.json" &&
   grep -q '"baseline": "track/frenet/brute-force"' "$tmp/b.json" && grep -q '"ratio"' "$tmp/b.json"; then ok
else bad "bench --json: $(cat "$tmp/b.json")"; fi

# The simulator: the built-in training race, deterministic.
if "$bin" sim --json >"$tmp/sim1.json" && "$bin" sim --json >"$tmp/sim2.json"; then ok; else bad "sim --json"; fi
for key in time rawTime contactPenalty trackLimitPenalty hasFinished contacts overtakes avgSpeed peakSpeed simTime wallTime realTimeFactor; do
  if grep -q "\"$key\":" "$tmp/sim1.json"; then ok; else bad "sim --json lacks $key"; fi
done
if diff <(grep -v -E 'wallTime|realTimeFactor' "$tmp/sim1.json") <(grep -v -E 'wallTime|realTimeFactor' "$tmp/sim2.json") >/dev/null; then ok
else bad "two runs of the same scenario differ"; fi
if grep -q '"hasFinished": 1' "$tmp/sim1.json"; then ok; else bad "training race not finished: $(cat "$tmp/sim1.json")"; fi
if "$bin" sim --trace "$tmp/trace.csv" >/dev/null && head -1 "$tmp/trace.csv" | grep -q "^t,x,y,yaw" && [ "$(wc -l <"$tmp/trace.csv")" -gt 1000 ]; then ok; else bad "sim --trace"; fi

# Generated scenarios: same seed, same file; it runs.
if "$bin" scenario generate --seed 11 >"$tmp/g1.yaml" && "$bin" scenario generate --seed 11 --out "$tmp/g2.yaml" 2>/dev/null &&
   cmp -s "$tmp/g1.yaml" "$tmp/g2.yaml"; then ok; else bad "scenario generate is not deterministic"; fi
if "$bin" scenario generate --seed 12 | cmp -s - "$tmp/g1.yaml"; then bad "seeds 11 and 12 gave the same scenario"; else ok; fi
if "$bin" sim --scenario "$tmp/g1.yaml" --json | grep -q '"npcs": 5'; then ok; else bad "sim on a generated scenario"; fi
if "$bin" scenario list | grep -qx "aichallenge2021-train"; then ok; else bad "scenario list"; fi
for cmd in "sim" "scenario" "scenario generate"; do
  # shellcheck disable=SC2086
  if "$bin" $cmd --help | grep -q "Options:"; then ok; else bad "--help for '$cmd'"; fi
done

# LiDAR: a scan as PCD, and the race with the sensor on.
if "$bin" lidar --time 5 --out "$tmp/scan.pcd" 2>/dev/null && grep -q "^FIELDS x y z intensity ring time" "$tmp/scan.pcd" &&
   [ "$(grep -c . "$tmp/scan.pcd")" -gt 3000 ]; then ok; else bad "lidar --out ascii"; fi
if "$bin" lidar --time 5 --binary --lidar os128 --out "$tmp/scan.bin.pcd" 2>/dev/null && grep -aq "^DATA binary" "$tmp/scan.bin.pcd"; then
  points=$(grep -a "^POINTS" "$tmp/scan.bin.pcd" | cut -d' ' -f2)
  header=$(grep -abo "^DATA binary" "$tmp/scan.bin.pcd" | cut -d: -f1)
  size=$(stat -c %s "$tmp/scan.bin.pcd")
  if [ $((size - header - 12)) -eq $((points * 22)) ] && [ "$points" -gt 100000 ]; then ok; else bad "binary PCD size"; fi
else bad "lidar --binary"; fi
if "$bin" sim --lidar competition --json | grep -q '"pointsPerScan"'; then ok; else bad "sim --lidar"; fi

# Perception against the simulator's truth.
if "$bin" perception-eval --json >"$tmp/pe.json" && grep -q '"paper"' "$tmp/pe.json" && grep -q '"frenet"' "$tmp/pe.json" &&
   grep -q '"truePositive"' "$tmp/pe.json" && grep -q '"scans": [1-9]' "$tmp/pe.json" &&
   grep -q '"carAsGround"' "$tmp/pe.json" && grep -q '"positionRmse"' "$tmp/pe.json"; then ok; else bad "perception-eval --json: $(head -c 300 "$tmp/pe.json")"; fi
# The range bins: the NPCs seen are among those present, the tracked among each, and the seen
# NPCs' range90 reaches at least as far as the present ones'.
if python3 -c "
import json, sys
t = json.load(open(sys.argv[1]))['tracking']
bins = t['rangeBins']
assert len(bins) == 10 and sum(b['npcs'] for b in bins) > 0, bins
assert all(b['seen'] <= b['npcs'] and b['tracked'] <= b['npcs'] and b['seenTracked'] <= b['seen'] for b in bins), bins
assert t['seen']['range90'] >= t['range90'], t
" "$tmp/pe.json"; then ok; else bad "perception-eval --json rangeBins"; fi

# Bad input.
printf '# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,1,1\n10,0,1\n' >"$tmp/ragged.csv"
expect_error "ragged.csv:3: 3 columns, but the first row (line 2) has 4" track info --track "$tmp/ragged.csv"
printf '0,0,1,1\n10,0,nan,1\n10,10,1,1\n0,10,1,1\n' >"$tmp/nan.csv"
expect_error "nan.csv: line 2: values must be finite" track info --track "$tmp/nan.csv"
printf '0,0,1,1\n10,0,0,1\n10,10,1,1\n0,10,1,1\n' >"$tmp/zero.csv"
expect_error "zero.csv: line 2: widths must be > 0" track info --track "$tmp/zero.csv"
printf '0,0,1,1\n10,0,1,1\n' >"$tmp/few.csv"
expect_error "few.csv: 2 centerline points; a closed track needs at least 4" track info --track "$tmp/few.csv"
printf '0,0,1,1\n10,0,1,1\n20,0,1,1\n30,0,1,1\n40,0,1,1\n50,0,1,1\n' >"$tmp/open.csv"
expect_error "open.csv: centerline is not closed" track info --track "$tmp/open.csv"
printf '0,0,1,1\n10,10,1,1\n10,0,1,1\n0,10,1,1\n' >"$tmp/cross.csv"
expect_error "cross.csv: centerline crosses itself" track info --track "$tmp/cross.csv"
printf '0,0,8,8\n10,0,8,8\n10,10,8,8\n0,10,8,8\n' >"$tmp/fold.csv"
expect_error "fold.csv: normals cross" track info --track "$tmp/fold.csv"
printf '<osm><node id="1"><tag k="local_x" v="0"/><tag k="local_y" v="0"/></node></osm>\n' >"$tmp/nolanelet.osm"
expect_error "nolanelet.osm: no lanelets" track info --map "$tmp/nolanelet.osm"
printf '<osm><node id="1">\n</osm>\n' >"$tmp/broken.osm"
expect_error "broken.osm: line 2: not valid XML" track info --map "$tmp/broken.osm"
expect_error "does not exist" track info --track "$tmp/missing.csv"
expect_error "excludes" track info --track "$shared/tracks/tracks/Spa.csv" --map "$src/data/maps/aichallenge2021/IndianapolisMotorSpeedway.osm"
expect_error "--origin 'north': expected two numbers" track info --map "$src/data/maps/aichallenge2021/IndianapolisMotorSpeedway.osm" --origin north
expect_error "--knot-spacing" track info --knot-spacing -1
expect_error "no benchmark named 'nope'" bench nope
expect_error "The following argument was not expected: --frobnicate" track info --frobnicate

expect_error "scenario 'nope': not a built-in scenario (aichallenge2021-train, blind-zone) and no such file" sim --scenario nope
printf 'name: s\nego: {x: -15, y: -6}\nnpcs:\n  - {name: a, csv: bad.csv}\n' >"$tmp/badnpc.yaml"
printf 'x,y,z,rx,ry,rz,speed\n1,0,2,0,90,0,5\n4,0,6,0,90\n' >"$tmp/bad.csv"
expect_error "bad.csv:3: 5 columns, but the first row (line 2) has 7" sim --scenario "$tmp/badnpc.yaml"
printf 'name: s\nego: {x: 0, y: 300}\n' >"$tmp/offtrack.yaml"
expect_error "ego: start (0.00, 300.00) is off the track" sim --scenario "$tmp/offtrack.yaml"
printf 'name: s\nego: {x: -15, y: -6}\nnpcs:\n  - {name: a, lane: {start_s: 100, offset: 0, speed: -5}}\n' >"$tmp/negspeed.yaml"
expect_error "npcs[0].lane.speed: speeds must be finite and >= 0, got -5" sim --scenario "$tmp/negspeed.yaml"
printf 'name: s\nego: {x: -15, y: -6}\nlaps: 2\n' >"$tmp/unknown.yaml"
expect_error "unknown key 'laps'" sim --scenario "$tmp/unknown.yaml"
expect_error "--seed is required" scenario generate
expect_error "--lidar: kinect not in" sim --lidar kinect
expect_error "--out is required" lidar --time 1
expect_error "--lidar: kinect not in" perception-eval --lidar kinect
expect_error "--ground: x not in {ray,map}" perception-eval --ground x
expect_error "--set perception.tracker.singer_time_constant=100: perception.tracker.singer_time_constant: must be in [0.05, 60] s" perception-eval --set perception.tracker.singer_time_constant=100
expect_error "unknown key 'perception.tracker.accel_sigma_s'" perception-eval --set perception.tracker.accel_sigma_s=3
# --set reaches the tracker: a near-constant-velocity model lags the launch more.
if "$bin" perception-eval --json --set perception.tracker.singer_time_constant=0.05 >"$tmp/pe-cv.json" &&
   python3 -c "
import json, sys
a, b = (json.load(open(f))['tracking'] for f in sys.argv[1:])
assert b['speedRmse'] > a['speedRmse'], (a['speedRmse'], b['speedRmse'])
" "$tmp/pe.json" "$tmp/pe-cv.json"; then ok; else bad "perception-eval --set perception.tracker.singer_time_constant"; fi
expect_error "--time 400 is past the scenario's time limit 300" lidar --time 400 --out "$tmp/x.pcd"

# Suzuka crosses itself at its crossover bridge: it loads, lists the crossing, and gets a raceline.
suzuka="$src/tests/data/tum/Suzuka.csv"
if "$bin" track info --track "$suzuka" | grep -q "^crossing     at (-924.6, 101.1), s = .* (a bridge)$" &&
   "$bin" track info --track "$suzuka" --json | grep -q '"sSecond"'; then ok
else bad "track info on Suzuka: $("$bin" track info --track "$suzuka" 2>&1)"; fi
if "$bin" raceline --track "$suzuka" --out "$tmp/suzuka.csv" >/dev/null &&
   "$bin" laptime --track "$suzuka" --line "$tmp/suzuka.csv" | grep -q "^lap time"; then ok
else bad "raceline on Suzuka"; fi
# A circle with a 9 m curl: the centerline crosses itself 11.6 m apart along it, a fold.
awk 'BEGIN { pi = atan2(0, -1); print "# x_m,y_m,w_tr_right_m,w_tr_left_m"
  for (k = 0; k < 720; k++) { a = 2 * pi * k / 720; b = exp(-((a - 1) / 0.05) ^ 2); t = a + 60 * (a - 1)
    printf "%.4f,%.4f,2,2\n", 100 * cos(a) + 9 * b * cos(t), 100 * sin(a) + 9 * b * sin(t) } }' >"$tmp/curl.csv"
expect_error "curl.csv: centerline crosses itself near (61.64, 79.00), between line 105 and line 113, 11.6 m apart along it: a loop that folds back" track info --track "$tmp/curl.csv"

# Monza as a raw GPS trace (every point moved by up to 0.8 m): at the default 0.2 m of smoothing its
# normals cross; the builder smooths more, says so, and the track loads with the defaults.
awk 'BEGIN { FS = "," } /^#/ { print; next }
  { printf "%.6f,%.6f,%s,%s\n", $1 + 0.8 * sin(NR * 2.39996), $2 + 0.8 * sin(NR * 1.31 + 0.7), $3, $4 }' \
  "$shared/tracks/tracks/Monza.csv" >"$tmp/noisy_monza.csv"
expect_error "noisy_monza.csv: normals cross at s = " track info --track "$tmp/noisy_monza.csv" --max-centerline-tolerance 0
if "$bin" track info --track "$tmp/noisy_monza.csv" 2>"$tmp/note.txt" | grep -q "^smoothing    1.25 m (raised: with 0.50 m: normals cross" &&
   grep -q "^slipstream: note: .*noisy_monza.csv: centerline smoothed to 1.25 m" "$tmp/note.txt"; then ok
else bad "a noisy centerline is smoothed until it loads: $(cat "$tmp/note.txt")"; fi

# A point given twice in a row loads (it crashed the smoother: a zero-length chord; found by fuzzing).
printf '# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,2,2\n100,0,2,2\n100,0,2,2\n100,100,2,2\n0,100,2,2\n' >"$tmp/dup.csv"
if "$bin" track info --track "$tmp/dup.csv" | grep -q "^points       437 knots"; then ok; else bad "a repeated point"; fi

# Raceline: optimize, write TUM's trajectory CSV, evaluate it and TUM's own line on equal terms.
# TUM's Monza line comes within 0.44 m of an edge: give ours the same corridor (--vehicle-width
# 0.88 --margin 0) for the comparison.
if "$bin" raceline --track "$shared/tracks/tracks/Monza.csv" --vehicle-width 0.88 --margin 0 \
     --out "$tmp/monza_traj.csv" --json >"$tmp/rl.json" &&
   head -1 "$tmp/monza_traj.csv" | grep -qx "# s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2"; then ok
else bad "raceline Monza: $(cat "$tmp/rl.json")"; fi
for key in lapTime length maxAbsKappa solveTime iterations lengthWeight search; do
  if grep -q "\"$key\":" "$tmp/rl.json"; then ok; else bad "raceline --json lacks $key"; fi
done
if "$bin" laptime --track "$shared/tracks/tracks/Monza.csv" --line "$tmp/monza_traj.csv" --json >"$tmp/lt.json" &&
   "$bin" laptime --track "$shared/tracks/tracks/Monza.csv" --line "$shared/tracks/racelines/Monza.csv" --json >"$tmp/tum.json"; then ok
else bad "laptime Monza"; fi
# Re-evaluating our own output reproduces the lap time it was written with (to 0.1 %), and it is
# at least as fast as TUM's line.
lap() { awk -F': ' '/^  "lapTime"/ { gsub(",", "", $2); print $2 }' "$1"; }
if awk -v ours="$(lap "$tmp/rl.json")" -v again="$(lap "$tmp/lt.json")" -v tum="$(lap "$tmp/tum.json")" \
     'BEGIN { d = ours - again; if (d < 0) d = -d; exit !(ours > 0 && d < 1e-3 * ours && again <= tum) }'
then ok; else bad "raceline/laptime consistency"; fi
# The same trajectory as TUM's tool writes traj_race_cl.csv: a run id and a parameter hash before the
# header, and the first point repeated as the last row with s = the lap length.
{ printf '# 6b1c3f0e-2d5a-4c8b-9e7f-0a1b2c3d4e5f\n# da39a3ee5e6b4b0d3255bfef95601890afd80709\n'
  cat "$tmp/monza_traj.csv"
  sed -n 2p "$tmp/monza_traj.csv" | awk -F'; ' -v OFS='; ' -v L="$(awk -F': ' '/^  "length"/ { gsub(",", "", $2); print $2 }' "$tmp/lt.json")" '{ $1 = sprintf("%.7f", L); print }'
} >"$tmp/traj_race_cl.csv"
if "$bin" laptime --track "$shared/tracks/tracks/Monza.csv" --line "$tmp/traj_race_cl.csv" --json >"$tmp/cl.json" &&
   [ "$(lap "$tmp/cl.json")" = "$(lap "$tmp/lt.json")" ]; then ok
else bad "laptime on a traj_race_cl.csv as TUM writes it: $(cat "$tmp/cl.json")"; fi
# A 2 cm corridor on 5 m points: the splines of weights 2 and 4 leave Catalunya's left limit by up
# to 0.2 m; the search skips them, says so, and returns a line on the track.
if "$bin" raceline --track "$shared/tracks/tracks/Catalunya.csv" --vehicle-width 0.02 --margin 0 --step 5 \
     --out "$tmp/cat.csv" --json >"$tmp/cat.json" && grep -q '"reason": "the line leaves the track' "$tmp/cat.json"; then ok
else bad "raceline skips a blend that leaves the track: $(cat "$tmp/cat.json")"; fi
# A lap from rest at the race's grid (track s = 186.3 m on the race map) is slower than the flying
# lap, starts at 0 m/s and says so.
if "$bin" laptime --line lane:center --standing-start --start-s 186.3 --json >"$tmp/standing.json" &&
   "$bin" laptime --line lane:center --json >"$tmp/flying.json" &&
   grep -q '"start": "standing"' "$tmp/standing.json" && grep -q '"minSpeed": 0.0' "$tmp/standing.json" &&
   awk -v s="$(lap "$tmp/standing.json")" -v f="$(lap "$tmp/flying.json")" 'BEGIN { exit !(s > f + 3) }'; then ok
else bad "laptime --standing-start: $(cat "$tmp/standing.json")"; fi
expect_error "--start-s needs --standing-start" laptime --line centerline --start-s 10
expect_error "--start-s 5000 is not within the lap of track" laptime --line centerline --standing-start --start-s 5000
for line in centerline lane:inner lane:center lane:outer; do
  if "$bin" laptime --line "$line" | grep -q "^lap time"; then ok; else bad "laptime --line $line"; fi
done
if "$bin" raceline --objective min-curvature --out "$tmp/mc.csv" | grep -q "^lap time"; then ok; else bad "raceline min-curvature on IMS"; fi
# The minimum-time line of the race map: faster than the lap-time blend it starts from, which it
# reports, and `laptime` finds the same lap time in the file it wrote (20 steps a stage, to keep the
# sanitizer build quick: 84.748 s against the blend's 84.812 s).
if "$bin" raceline --objective min-time --min-time-steps 20 --out "$tmp/mt.csv" --json >"$tmp/mt.json" &&
   grep -q '"kept": "min-time"' "$tmp/mt.json" && grep -q '"objective": "min-time"' "$tmp/mt.json" &&
   "$bin" laptime --line "$tmp/mt.csv" --json >"$tmp/mt_lt.json" &&
   awk -v mt="$(lap "$tmp/mt.json")" -v again="$(lap "$tmp/mt_lt.json")" \
       -v blend="$(awk -F': ' '/"blendLapTime"/ { gsub(",", "", $2); print $2 }' "$tmp/mt.json")" \
       'BEGIN { d = mt - again; if (d < 0) d = -d; exit !(mt > 0 && mt < blend - 0.05 && d < 1e-3 * mt) }'
then ok; else bad "raceline --objective min-time: $(cat "$tmp/mt.json")"; fi
expect_error "--min-time-steps: Value 0 not in range 1 to 100000" raceline --out "$tmp/x.csv" --objective min-time --min-time-steps 0
for cmd in "raceline" "laptime"; do
  if "$bin" $cmd --help | grep -q "Options:"; then ok; else bad "--help for '$cmd'"; fi
done
# The car's envelope: written, read back to the same lap, TUM's files read with TUM's model, and
# broken files named.
"$bin" ggv --out "$tmp/env.csv" --tum-dir "$tmp/tum" >"$tmp/ggv.txt" || bad "ggv: $(cat "$tmp/ggv.txt")"
if grep -q "^   40.0 |" "$tmp/ggv.txt" && [ -s "$tmp/tum/ggv.csv" ] && [ -s "$tmp/tum/ax_max_machines.csv" ]; then ok; else bad "ggv output: $(head -5 "$tmp/ggv.txt")"; fi
"$bin" laptime --line centerline --speed-model envelope --json >"$tmp/l1.json"
"$bin" laptime --line centerline --envelope "$tmp/env.csv" --json >"$tmp/l2.json"
"$bin" laptime --line centerline --json >"$tmp/l3.json"
"$bin" laptime --line centerline --envelope "$tmp/tum/ggv.csv" --json >"$tmp/l4.json"
own=$(lap "$tmp/l1.json"); from_file=$(lap "$tmp/l2.json"); point_mass=$(lap "$tmp/l3.json"); tum=$(lap "$tmp/l4.json")
# The file is the vehicle's own envelope bit for bit; the point mass is optimistic about this car;
# TUM's model of the same car, without the banking, slower still.
if [ "$own" = "$from_file" ] && awk -v e="$own" -v p="$point_mass" -v t="$tum" 'BEGIN { exit !(p < e && e < t) }'; then ok
else bad "laptime: envelope $own, from its file $from_file, point mass $point_mass, TUM's $tum"; fi
sed '3s/^0,-0.1,0.25,/0,-0.1,0,/' "$tmp/env.csv" >"$tmp/badenv.csv"
expect_error "badenv.csv:3: lateral_ratio must ascend within each speed and bank" laptime --line centerline --envelope "$tmp/badenv.csv"
expect_error "--speed-model: bogus not in {point-mass,envelope}" laptime --line centerline --speed-model bogus
expect_error "nope.yaml: cannot read" ggv --vehicle "$tmp/nope.yaml"
printf '# x_m,y_m\n0,0\n1,oops\n2,2\n' >"$tmp/badline.csv"
expect_error "badline.csv:3: column 2 is not a number: 'oops'" laptime --line "$tmp/badline.csv"
sed -n '1,400p' "$shared/tracks/racelines/Monza.csv" >"$tmp/half.csv"
printf '%s\n' "-3.203116,1.282051" "500,500" >>"$tmp/half.csv"
expect_error "half.csv:402: point (500.00, 500.00) is" laptime --track "$shared/tracks/tracks/Monza.csv" --line "$tmp/half.csv"
{ head -1 "$shared/tracks/racelines/Monza.csv"; tail -n +2 "$shared/tracks/racelines/Monza.csv" | tac; } >"$tmp/reverse.csv"
expect_error "it must go once round, the same way as the track" laptime --track "$shared/tracks/tracks/Monza.csv" --line "$tmp/reverse.csv"
expect_error "narrower than the car (30.00 m)" raceline --out "$tmp/x.csv" --vehicle-width 30
expect_error "--vehicle-width: must be a finite number > 0, got 0 (see --help)" raceline --out "$tmp/x.csv" --vehicle-width 0
expect_error "--margin: must be a finite number >= 0, got -1 (see --help)" raceline --out "$tmp/x.csv" --margin -1
expect_error "fold.csv: normals cross" raceline --track "$tmp/fold.csv" --out "$tmp/x.csv"
expect_error "--line 'lane:middle': unknown lane" laptime --line lane:middle
expect_error "--out is required" raceline
expect_error "--objective: fastest not in" raceline --out "$tmp/x.csv" --objective fastest
expect_error "vehicle 'builtin:kart': unknown built-in" laptime --line centerline --vehicle builtin:kart
expect_error "nothing.csv: cannot read" laptime --line "$tmp/nothing.csv"

# The race with the full stack: deterministic, with every key docs/formats.md documents.
if "$bin" race --json >"$tmp/race1.json" && "$bin" race --json >"$tmp/race2.json"; then ok; else bad "race --json"; fi
for key in time rawTime contactPenalty trackLimitPenalty hasFinished contacts overtakes npcs avgSpeed peakSpeed freeLapTime timeOverFreeLap perception control; do
  if grep -q "\"$key\":" "$tmp/race1.json"; then ok; else bad "race --json lacks $key"; fi
done
# Wall-clock figures (compute latencies, wall time) differ between runs; the race must not.
clock='wallTime|racelineSolveTime|"mean"|"p99"|"max"'
if diff <(grep -v -E "$clock" "$tmp/race1.json") <(grep -v -E "$clock" "$tmp/race2.json") >/dev/null; then ok
else bad "two races of the same scenario differ"; fi
if grep -q '"hasFinished": 1' "$tmp/race1.json" && grep -q '"contacts": 0' "$tmp/race1.json"; then ok
else bad "the training race did not finish without contact: $(head -12 "$tmp/race1.json")"; fi
if "$bin" race --no-npcs --controller pure-pursuit | grep -q "^free lap"; then ok; else bad "race --no-npcs"; fi
# The cache: the second race reads the free lap and the planner's lines the first stored, and
# scores the same.
if "$bin" race --cache "$tmp/flc" --json >"$tmp/flc1.json" &&
   "$bin" race --cache "$tmp/flc" --json >"$tmp/flc2.json"; then ok; else bad "race --cache"; fi
if grep -q '"freeLapCached": false' "$tmp/flc1.json" && grep -q '"freeLapCached": true' "$tmp/flc2.json" &&
   [ "$(ls "$tmp/flc"/free-lap-*.json | wc -l)" -eq 1 ] && [ "$(ls "$tmp/flc"/lines-*.bin | wc -l)" -eq 1 ] &&
   grep -q '"racelineSolveTime": 0.0' "$tmp/flc2.json"; then ok; else bad "cache not used: $(ls "$tmp/flc")"; fi
if diff <(grep -v -E "$clock|freeLapCached" "$tmp/race1.json") <(grep -v -E "$clock|freeLapCached" "$tmp/flc2.json") >/dev/null; then ok
else bad "a race with a cached free lap differs from one that ran it"; fi
# The same with the slipstream preset, whose envelope limits and steering read each point's bank:
# the first race builds its lines (and stores them), the second reads them.
if "$bin" race --preset slipstream --cache "$tmp/flcs" --json >"$tmp/flc3.json" &&
   grep -q '"freeLapCached": false' "$tmp/flc3.json" && ! grep -q '"racelineSolveTime": 0.0' "$tmp/flc3.json" &&
   "$bin" race --preset slipstream --cache "$tmp/flcs" --json >"$tmp/flc4.json" &&
   grep -q '"freeLapCached": true' "$tmp/flc4.json" && grep -q '"racelineSolveTime": 0.0' "$tmp/flc4.json" &&
   diff <(grep -v -E "$clock|freeLapCached" "$tmp/flc3.json") <(grep -v -E "$clock|freeLapCached" "$tmp/flc4.json") >/dev/null; then ok
else bad "a slipstream race on cached lines differs from one that built them"; fi
# A generated scenario has the training start and other NPCs: the same entry.
"$bin" scenario generate --seed 3 --out "$tmp/g3.yaml" >/dev/null 2>&1
if "$bin" race --scenario "$tmp/g3.yaml" --cache "$tmp/flc" --json | grep -q '"freeLapCached": true'; then ok
else bad "a generated scenario (same start, other NPCs) did not share the cached free lap"; fi
if "$bin" race --cache "$tmp/flc" --grip-scale 0.75 --json | grep -q '"freeLapCached": false' &&
   [ "$(ls "$tmp/flc"/lines-*.bin | wc -l)" -eq 2 ]; then ok
else bad "other race options reused a cached free lap or lines"; fi
for f in "$tmp/flc"/*.json; do echo "not json" >"$f"; done
expect_error "not a free-lap cache entry (not JSON); delete it" race --cache "$tmp/flc"
for f in "$tmp/flc"/*.bin; do head -c 100 /dev/urandom >"$f"; done
expect_error "not a lines cache entry (no SLLINES3 header); delete it" race --cache "$tmp/flc"
touch "$tmp/flc-file"
expect_error "cache $tmp/flc-file: cannot create the directory" race --cache "$tmp/flc-file"

if "$bin" race --scenario blind-zone --json | grep -q '"npcs": 2'; then ok; else bad "race blind-zone"; fi
if "$bin" race --help | grep -q -- "--perception-latency"; then ok; else bad "race --help"; fi
# The version is the build's commit (git describe), written at build time.
if "$bin" --version | grep -qE '^slipstream 0\.[0-9]+\.[0-9]+\+([0-9a-f]{7,}|unknown)(-dirty)?$'; then ok
else bad "--version: $("$bin" --version)"; fi
expect_error "--perception-latency soon: latency.perception: must be a number, got 'soon'" race --perception-latency soon
expect_error "--controller lqr: control.controller: must be mpc or pure-pursuit, got 'lqr'" race --controller lqr
expect_error "--mpc-model lateral: control.mpc.model: must be kinematic or dynamic, got 'lateral'" race --mpc-model lateral
if "$bin" race --mpc-model dynamic --no-npcs --json | grep -q '"hasFinished": 1'; then ok; else bad "race --mpc-model dynamic"; fi
expect_error "scenario 'nope': not a built-in scenario" race --scenario nope
# The lateral nudge shifts the path in the training race (npc5 between two lanes at 22 s); off,
# the default, is the paper's stack, and says so.
"$bin" race --nudge on --out "$tmp/nudge" --json >"$tmp/nudge.json"
if grep -q '"nudge": "on"' "$tmp/nudge.json" && grep -q ',shifted,' "$tmp/nudge/scans.csv"; then ok
else bad "race --nudge on: shifts the path in the training race"; fi
if "$bin" race --no-npcs --json | grep -q '"nudge": "off"'; then ok; else bad "race: nudge off by default"; fi
# --preset slipstream's race (the predictive planner: 100.488 s, 0 contacts, 4/5) is pinned by
# tests/race_golden_test.sh.
# An option given with the preset wins over it.
if "$bin" race --preset slipstream --nudge off --no-npcs --json | grep -q '"nudge": "off"'; then ok
else bad "race --preset slipstream --nudge off"; fi
expect_error "--preset: fast not in {paper,slipstream}" race --preset fast
expect_error "--nudge 'sometimes': expected on or off" race --nudge sometimes
expect_error "--nudge-clearance 20: planning.nudge.clearance: must be in (0, 10] m" race --nudge-clearance 20

# One config: --print-config writes every key, and racing that file is the same race bit for bit.
if "$bin" race --print-config >"$tmp/c.yaml" && [ "$(grep -c ':' "$tmp/c.yaml")" -gt 80 ] &&
   "$bin" race --config "$tmp/c.yaml" --json >"$tmp/c.json" &&
   node "$src/tests/json_equal.mjs" "$tmp/race1.json" "$tmp/c.json" >"$tmp/c.diff"; then ok
else bad "race --config (--print-config) differs from race: $(head -3 "$tmp/c.diff")"; fi
if "$bin" race --preset slipstream --print-config | grep -q "^    model: dynamic$" &&
   "$bin" race --config builtin:slipstream --print-config | cmp -s - <("$bin" race --preset slipstream --print-config); then ok
else bad "--preset slipstream = --config builtin:slipstream"; fi
# --set of a nested key changes the race; a shorthand is its key.
"$bin" race --set planning.lines.speed_scale=0.9 --json >"$tmp/set.json"
if ! grep -q "$(grep '"time"' "$tmp/race1.json")" "$tmp/set.json"; then ok; else bad "--set planning.lines.speed_scale changed nothing"; fi
if "$bin" race --speed-scale 0.9 --print-config | cmp -s - <("$bin" race --set planning.lines.speed_scale=0.9 --print-config); then ok
else bad "--speed-scale is not planning.lines.speed_scale"; fi
if "$bin" race --check | grep -q "^ok: aichallenge2021-train with the paper config"; then ok; else bad "race --check"; fi
# A bad key, type or range in a file or --set: one line with the file, line and the key's path.
printf 'planning:
  selector:
    pause_scans: 20
    pause: 3
' >"$tmp/badkey.yaml"
expect_error "badkey.yaml:4: unknown key 'planning.selector.pause' (allowed here: occupied_above" race --config "$tmp/badkey.yaml"
printf 'control:
  mpc:
    horizon: many
' >"$tmp/badtype.yaml"
expect_error "badtype.yaml:3: control.mpc.horizon: must be an integer, got 'many'" race --config "$tmp/badtype.yaml"
printf 'planning:
  lines:
    grip_scale: 3
' >"$tmp/badrange.yaml"
expect_error "badrange.yaml:3: planning.lines.grip_scale: must be in (0, 1.5]" race --config "$tmp/badrange.yaml" --json
expect_error "--set planning.pause_scans=20: unknown key 'planning.pause_scans' (allowed here: strategy, lines, selector, nudge, publisher, predictive); did you mean planning.selector.pause_scans?" race --set planning.pause_scans=20
expect_error "--set control.mpc.horizon=500: control.mpc.horizon: must be 2..200 steps" race --set control.mpc.horizon=500
expect_error "config 'builtin:fast': no such built-in config (built-in: paper, slipstream)" race --config builtin:fast
expect_error "$tmp/none.yaml: cannot read" race --config "$tmp/none.yaml"
expect_error "--preset excludes --config" race --config "$tmp/c.yaml" --preset slipstream

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
