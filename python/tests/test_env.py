"""RaceEnv and VectorRaceEnv: the Gymnasium protocol, driven by a driver written in Python."""

import math
import unittest

import numpy as np

import slipstream
from slipstream import spaces

WHEELBASE = 2.9718  # the Dallara AV-21's, data/vehicles/dallara_av21.yaml


class PurePursuit:
    """Pure pursuit (Coulter 1992) on a line `offset` m left of the centerline, at the speed the
    curvature ahead allows: the simplest driver a Python user would write."""

    def __init__(self, track, offset=-4.0, lateral_accel=7.0, max_speed=40.0):
        self.track, self.offset = track, offset
        self.lateral_accel, self.max_speed = lateral_accel, max_speed
        self.curvature = track.curvature
        self.knot = track.length / len(track.s)

    def __call__(self, obs):
        x, y, yaw, vx = obs["odometry"][:4]
        s, _ = self.track.to_frenet(np.array([x, y]))
        lookahead = max(10.0, 0.7 * vx)
        target = self.track.to_map(s + lookahead, np.array([self.offset]))[0]
        alpha = math.atan2(target[1] - y, target[0] - x) - yaw
        distance = math.hypot(target[0] - x, target[1] - y)
        steering = math.atan(2.0 * WHEELBASE * math.sin(alpha) / distance)
        ahead = (int(s[0] / self.knot) + np.arange(0, 150, 5)) % len(self.curvature)
        kappa = np.abs(self.curvature[ahead]).max()
        speed = min(self.max_speed, math.sqrt(self.lateral_accel / max(kappa, 1e-6)))
        return np.array([np.clip(2.0 * (speed - vx), -8.0, 6.0),
                         np.clip(steering, -0.279, 0.279)])


def run(env, driver, seed=None, steps=None):
    obs, info = env.reset(seed=seed)
    trace = [obs["odometry"].copy()]
    rewards = []
    terminated = truncated = False
    while not (terminated or truncated) and (steps is None or len(rewards) < steps):
        obs, reward, terminated, truncated, info = env.step(driver(obs))
        trace.append(obs["odometry"].copy())
        rewards.append(reward)
    return np.array(trace), np.array(rewards), terminated, truncated, info


def short_scenario(seed, time_limit):
    g = slipstream.scenario.generate(seed)
    yaml = g.yaml.replace("time_limit: 300", f"time_limit: {time_limit}")
    return slipstream.scenario.Scenario(yaml=yaml, name=f"short-{seed}")


class RaceEnvTest(unittest.TestCase):
    def test_a_pure_pursuit_driver_in_python_completes_the_training_lap(self):
        env = slipstream.RaceEnv("aichallenge2021-train")
        trace, rewards, terminated, truncated, info = run(env, PurePursuit(env.track))
        self.assertTrue(terminated)
        self.assertFalse(truncated)
        score = info["score"]
        self.assertEqual(score["hasFinished"], 1)
        self.assertLess(score["rawTime"], 150.0)
        # The rewards add up to the lap's progress less 40 m per second of penalty.
        penalty = score["contactPenalty"] + score["trackLimitPenalty"]
        self.assertAlmostEqual(rewards.sum(), info["progress"] - 40.0 * penalty, places=6)
        self.assertGreater(info["progress"], env.track.length - 1.0)
        self.assertEqual(len(rewards), round(info["time"] / env.control_period))

    def test_race_takes_the_same_driver_as_a_callback(self):
        track = slipstream.Track.load()
        result = slipstream.race("aichallenge2021-train", driver=PurePursuit(track))
        env = slipstream.RaceEnv("aichallenge2021-train")
        *_, info = run(env, PurePursuit(env.track))
        self.assertEqual(result["driver"], "python")
        for key, value in info["score"].items():
            self.assertEqual(result[key], value, key)

    def test_reset_with_a_seed_repeats_the_episode_and_another_seed_does_not(self):
        # "generated": the seed draws the scenario (its NPCs, which the LiDAR sees).
        env = slipstream.RaceEnv("generated", lidar="competition")
        driver = PurePursuit(env.track)
        a = run(env, driver, seed=5, steps=60)
        lidar_a = env.step(driver({"odometry": a[0][-1]}))[0]["lidar"].copy()
        b = run(env, driver, seed=5, steps=60)
        lidar_b = env.step(driver({"odometry": b[0][-1]}))[0]["lidar"].copy()
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[1], b[1])
        np.testing.assert_array_equal(lidar_a, lidar_b)
        run(env, driver, seed=6, steps=60)
        self.assertEqual(env.reset()[1]["seed"], 7)  # no seed: the next
        c = run(env, driver, seed=6, steps=60)
        lidar_c = env.step(driver({"odometry": c[0][-1]}))[0]["lidar"]
        self.assertFalse(np.array_equal(lidar_a, lidar_c))

    def test_observations_have_their_dtypes_and_shapes(self):
        env = slipstream.RaceEnv("aichallenge2021-train", lidar="competition", perception=True)
        obs, info = env.reset(seed=1)
        self.assertEqual(set(obs), {"odometry", "lidar", "lane_counts", "lane_occupied"})
        self.assertEqual((obs["odometry"].dtype, obs["odometry"].shape), (np.float64, (6,)))
        self.assertEqual(obs["lidar"].dtype, spaces.POINT_DTYPE)
        self.assertEqual(obs["lidar"].ndim, 1)
        self.assertGreater(len(obs["lidar"]), 1000)
        self.assertFalse(obs["lidar"].flags.writeable)
        self.assertEqual((obs["lane_counts"].dtype, obs["lane_counts"].shape), (np.int32, (3,)))
        self.assertEqual(obs["lane_occupied"].dtype, np.bool_)
        self.assertTrue(info["lidar_new"])
        self.assertGreater(obs["lane_counts"].sum(), 0)  # the five NPCs ahead on the grid
        self.assertTrue(env.observation_space["odometry"].contains(obs["odometry"]))
        self.assertTrue(env.observation_space["lidar"].contains(obs["lidar"]))
        self.assertTrue(env.observation_space["lane_counts"].contains(obs["lane_counts"]))
        self.assertTrue(env.observation_space["lane_occupied"].contains(obs["lane_occupied"]))
        first = obs["lidar"]
        for _ in range(5):  # 10 Hz scans at 50 Hz control: a new scan every fifth step
            obs, _, _, _, info = env.step([1.0, 0.0])
        self.assertTrue(info["lidar_new"])
        self.assertGreater(len(first), 1000)  # the old view stays valid: it keeps its scan
        self.assertTrue(np.all(np.isfinite(first["x"])))
        self.assertEqual(env.action_space.shape, (2,))
        self.assertEqual(env.action_space.high[1], 0.279)
        self.assertTrue(env.action_space.contains(env.action_space.sample()))

    def test_bad_actions_and_options_are_value_errors_naming_the_field(self):
        env = slipstream.RaceEnv()
        with self.assertRaises(RuntimeError):
            env.step([0.0, 0.0])  # before reset
        env.reset()
        with self.assertRaisesRegex(ValueError, r"^action\.acceleration = nan: must be finite"):
            env.step([float("nan"), 0.0])
        with self.assertRaisesRegex(ValueError, r"^action\.steering_angle = 0\.5: must be within "
                                                r"\[-0\.279, 0\.279\] rad"):
            env.step(np.array([0.0, 0.5]))
        with self.assertRaisesRegex(ValueError, "action: expected 2 numbers"):
            env.step([1.0, 0.0, 0.0])
        with self.assertRaisesRegex(ValueError, "perception: needs a LiDAR"):
            slipstream.RaceEnv(perception=True)
        with self.assertRaisesRegex(ValueError, "lidar = 3"):
            slipstream.RaceEnv(lidar=3)
        with self.assertRaisesRegex(ValueError, "unknown LiDAR|lidar"):
            slipstream.RaceEnv(lidar="hdl64")
        obs, *_ = env.step([1.0, 0.0])  # nothing bad was applied
        self.assertAlmostEqual(obs["odometry"][3], 0.02 * 1.0, delta=0.01)


class VectorRaceEnvTest(unittest.TestCase):
    def test_the_vector_env_gives_what_n_single_envs_give(self):
        n, steps = 3, 250
        vec = slipstream.VectorRaceEnv(n, scenario="generated", threads=2)
        self.assertEqual(vec.threads, 2)
        singles = [slipstream.RaceEnv("generated") for _ in range(n)]
        drivers = [PurePursuit(e.track) for e in singles]
        obs, info = vec.reset(seed=10)
        self.assertEqual(obs["odometry"].shape, (n, 6))
        np.testing.assert_array_equal(info["seed"], [10, 11, 12])
        single_obs = [e.reset(seed=10 + i)[0] for i, e in enumerate(singles)]
        for _ in range(steps):
            actions = np.array([d({"odometry": o}) for d, o in zip(drivers, obs["odometry"])])
            obs, rewards, terminated, truncated, info = vec.step(actions)
            for i, e in enumerate(singles):
                o, r, te, tr, _ = e.step(drivers[i](single_obs[i]))
                single_obs[i] = o
                np.testing.assert_array_equal(obs["odometry"][i], o["odometry"])
                self.assertEqual(rewards[i], r)
                self.assertEqual((terminated[i], truncated[i]), (te, tr))
        with self.assertRaisesRegex(ValueError, r"^env 1: action\.steering_angle"):
            vec.step(np.array([[0.0, 0.0], [0.0, 1.0], [0.0, 0.0]]))
        with self.assertRaisesRegex(ValueError, r"actions: expected shape \(3, 2\)"):
            vec.step(np.zeros((2, 2)))

    def test_an_ended_race_is_reset_by_the_next_step(self):
        # A 1 s time limit: the 50th step truncates, the 51st resets with the env's next seed.
        vec = slipstream.VectorRaceEnv(2, scenario=short_scenario(4, 1), threads=2)
        vec.reset(seed=20)
        actions = np.array([[2.0, 0.0], [2.0, 0.0]])
        for step in range(50):
            obs, rewards, terminated, truncated, info = vec.step(actions)
        self.assertTrue(np.all(truncated))
        self.assertFalse(np.any(terminated))
        self.assertEqual(info["score"][0]["hasFinished"], 0)
        obs, rewards, terminated, truncated, info = vec.step(actions)
        np.testing.assert_array_equal(info["reset"], [True, True])
        np.testing.assert_array_equal(rewards, [0.0, 0.0])
        np.testing.assert_array_equal(info["seed"], [22, 23])
        np.testing.assert_array_equal(info["time"], [0.0, 0.0])


if __name__ == "__main__":
    unittest.main()
