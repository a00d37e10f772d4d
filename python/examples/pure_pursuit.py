"""A driver in a dozen lines: pure pursuit on a line 4 m outside the centerline of the built-in
IMS map, at 40 m/s or what the curvature ahead allows, racing the training race's five NPCs.

    build/python/python python/examples/pure_pursuit.py
"""

import numpy as np

import slipstream

track = slipstream.Track.load()  # the built-in IMS race map
line = slipstream.raceline.optimize(track)
print(f"{track.name}: {track.length:.1f} m; optimized line {line.lap_time:.3f} s flying")

env = slipstream.RaceEnv("aichallenge2021-train")
obs, info = env.reset(seed=1)
terminated = truncated = False
while not (terminated or truncated):
    x, y, yaw, vx = obs["odometry"][:4]
    s, _ = track.to_frenet(np.array([x, y]))
    tx, ty = track.to_map(s + max(10.0, 0.7 * vx), np.array([-4.0]))[0]
    alpha = np.arctan2(ty - y, tx - x) - yaw
    steering = np.arctan(2 * 2.9718 * np.sin(alpha) / np.hypot(tx - x, ty - y))
    ahead = (s + np.arange(0.0, 150.0, 5.0)) % track.length
    kappa = np.abs(np.interp(ahead, track.s, track.curvature)).max()
    speed = min(40.0, np.sqrt(7.0 / max(kappa, 1e-6)))
    obs, reward, terminated, truncated, info = env.step(
        [np.clip(2.0 * (speed - vx), -8.0, 6.0), np.clip(steering, -0.279, 0.279)])
score = info["score"]
print(f"finished {bool(score['hasFinished'])} in {score['time']:.3f} s, "
      f"{score['contacts']} contacts, {score['overtakes']} of {score['npcs']} overtaken")
