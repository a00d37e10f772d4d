"""slipstream's library from Python: tracks, racelines, scenarios and the stack's race, checked
against the C++ command line where both give the same thing."""

import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import slipstream

SOURCE = os.environ.get("SLIPSTREAM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("SLIPSTREAM_BINARY", "slipstream")
MONZA = os.path.join(SOURCE, "..", "shared", "data", "tracks", "tracks", "Monza.csv")
IMS_OSM = os.path.join(SOURCE, "data", "maps", "aichallenge2021", "IndianapolisMotorSpeedway.osm")


def cli_json(*args):
    return json.loads(subprocess.run([BINARY, *args, "--json"], check=True, capture_output=True,
                                     text=True).stdout)


class TrackTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.track = slipstream.Track.load()

    def test_the_builtin_map_has_per_knot_arrays(self):
        t = self.track
        n = len(t.s)
        self.assertAlmostEqual(t.length, cli_json("track", "info")["lapLength"], places=6)
        self.assertEqual(n, cli_json("track", "info")["points"])
        self.assertEqual(t.centerline.shape, (n, 2))
        for name in ("heading", "curvature", "width_left", "width_right", "banking", "elevation"):
            self.assertEqual(getattr(t, name).shape, (n,), name)
            self.assertEqual(getattr(t, name).dtype, np.float64, name)
        self.assertTrue(np.all(t.width_left > 0) and np.all(t.width_right > 0))
        # IMS is counter-clockwise with its turns banked left-side down (TUM's sign: < 0).
        self.assertFalse(t.clockwise)
        self.assertLess(t.banking.min(), np.deg2rad(-8))

    def test_frenet_projection_is_vectorized_and_inverts_to_map(self):
        t = self.track
        rng = np.random.default_rng(1)
        s = rng.uniform(0, t.length, 500)
        d = rng.uniform(-5, 5, 500)
        xy = t.to_map(s, d)
        self.assertEqual(xy.shape, (500, 2))
        s2, d2 = t.to_frenet(xy)
        ds = np.abs((s2 - s + t.length / 2) % t.length - t.length / 2)
        self.assertLess(ds.max(), 1e-6)
        self.assertLess(np.abs(d2 - d).max(), 1e-6)
        self.assertTrue(np.all(t.contains(xy)))
        self.assertFalse(t.contains(t.to_map(np.array([10.0]), np.array([60.0])))[0])
        s1, d1 = t.to_frenet(xy[0])  # one point
        self.assertEqual(s1.shape, (1,))

    def test_other_sources_load_and_bad_ones_say_why(self):
        osm = slipstream.Track.load(IMS_OSM)
        self.assertAlmostEqual(osm.length, self.track.length, delta=1.0)
        if os.path.exists(MONZA):
            self.assertGreater(slipstream.Track.load(MONZA).length, 5000)
        with self.assertRaisesRegex(ValueError, "no-such.csv: no such file"):
            slipstream.Track.load("no-such.csv")
        with tempfile.NamedTemporaryFile("w", suffix=".csv") as f:
            f.write("# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,5,5\n1,zero,5,5\n")
            f.flush()
            with self.assertRaisesRegex(ValueError, f"{f.name}:3") as raised:
                slipstream.Track.load(f.name)
            # The command line's message, word for word.
            cli = subprocess.run([BINARY, "track", "info", "--track", f.name],
                                 capture_output=True, text=True)
            self.assertNotEqual(cli.returncode, 0)
            self.assertEqual(cli.stderr.strip(), f"slipstream: {raised.exception}")
        with self.assertRaisesRegex(ValueError, "knot_spacing = -1"):
            slipstream.Track.load(knot_spacing=-1)
        with self.assertRaisesRegex(ValueError, r"xy: expected shape \(2,\) or \(n, 2\)"):
            self.track.to_frenet(np.zeros((4, 3)))


class RacelineTest(unittest.TestCase):
    def test_optimize_matches_the_raceline_command(self):
        track = slipstream.Track.load()
        line = slipstream.raceline.optimize(track)
        with tempfile.TemporaryDirectory() as tmp:
            cli = cli_json("raceline", "--out", os.path.join(tmp, "line.csv"))
        self.assertAlmostEqual(line.lap_time, cli["lapTime"], places=9)
        self.assertAlmostEqual(line.length_weight, cli["lengthWeight"], places=12)
        self.assertEqual(line.points.shape, (len(line.s), 2))
        self.assertTrue(np.all(line.speed > 0))
        # The lap time is the profile's: Σ 2 ds / (v_i + v_{i+1}) round the closed line.
        ds = np.diff(np.append(line.s, line.length))
        v = line.speed
        self.assertAlmostEqual(np.sum(2 * ds / (v + np.roll(v, -1))), line.lap_time, places=6)
        # The laptime of the optimized line's own points is its lap time.
        self.assertAlmostEqual(slipstream.laptime(track, line), line.lap_time, delta=0.05)

    def test_laptime_of_the_centerline_matches_the_laptime_command(self):
        track = slipstream.Track.load()
        cli = cli_json("laptime", "--line", "centerline")
        self.assertAlmostEqual(slipstream.laptime(track, track.centerline), cli["lapTime"],
                               places=9)

    def test_a_line_off_the_track_is_a_value_error(self):
        track = slipstream.Track.load()
        s = track.s
        off = track.to_map(s, np.full_like(s, 40.0))
        with self.assertRaisesRegex(ValueError, "^line: "):
            slipstream.laptime(track, off)
        with self.assertRaisesRegex(ValueError, "objective = 'fastest'"):
            slipstream.raceline.optimize(track, objective="fastest")


class ScenarioAndRaceTest(unittest.TestCase):
    def test_generate_is_the_scenario_command(self):
        a = slipstream.scenario.generate(7)
        cli = subprocess.run([BINARY, "scenario", "generate", "--seed", "7"], check=True,
                             capture_output=True, text=True).stdout
        self.assertEqual(a.yaml, cli)
        self.assertNotEqual(a.yaml, slipstream.scenario.generate(8).yaml)
        with self.assertRaisesRegex(ValueError, "seed = -1"):
            slipstream.scenario.generate(-1)
        self.assertIn("aichallenge2021-train", slipstream.scenario.builtin())

    def test_race_gives_the_race_json_object(self):
        got = slipstream.race("aichallenge2021-train", no_npcs=True)
        cli = cli_json("race", "--no-npcs")
        self.assertEqual(list(got.keys()), list(cli.keys()))
        # Measured compute times differ from run to run; everything raced is equal.
        for key in ("time", "rawTime", "hasFinished", "contacts", "distance", "avgSpeed",
                    "peakSpeed", "freeLapTime", "strategy", "controller", "preset", "scenario",
                    "faults"):
            self.assertEqual(got[key], cli[key], key)

    def test_a_generated_scenario_races_and_bad_configs_say_why(self):
        scenario = slipstream.scenario.generate(3)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "s.yaml")
            scenario.save(path)
            self.assertEqual(slipstream.scenario.load(path).yaml, scenario.yaml)
        with self.assertRaisesRegex(ValueError, "no-such-preset"):
            slipstream.race(config="no-such-preset")
        with self.assertRaisesRegex(ValueError, "planning.lines.grip_scale"):
            slipstream.race(sets=["planning.lines.grip_scale=7"])
        with self.assertRaisesRegex(ValueError, "scenario 'nowhere'"):
            slipstream.race("nowhere")


if __name__ == "__main__":
    unittest.main()
