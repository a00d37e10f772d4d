"""The environments' spaces: Gymnasium's when it is installed, else small stand-ins with the same
attributes (shape, dtype, low, high, contains, sample) so that code written for Gymnasium runs."""

import numpy as np

try:
    import gymnasium as _gym

    HAVE_GYMNASIUM = True
except ImportError:  # plain duck typing
    _gym = None
    HAVE_GYMNASIUM = False

# One LiDAR return as the simulator writes it (sensor frame, m; intensity in [0, 1]; the laser's
# channel; s after the scan's start): sensor_msgs/PointCloud2's fields.
POINT_DTYPE = np.dtype({"names": ["x", "y", "z", "intensity", "ring", "time"],
                        "formats": ["<f4", "<f4", "<f4", "<f4", "<u2", "<f4"],
                        "offsets": [0, 4, 8, 12, 16, 20], "itemsize": 24})

if HAVE_GYMNASIUM:
    Box = _gym.spaces.Box
    Dict = _gym.spaces.Dict
    MultiBinary = _gym.spaces.MultiBinary
    Space = _gym.spaces.Space
else:

    class Space:
        def __init__(self, shape=None, dtype=None, seed=None):
            self.shape = shape
            self.dtype = None if dtype is None else np.dtype(dtype)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

    class Box(Space):
        """Gymnasium's Box: an array of `shape` within [low, high]."""

        def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
            shape = tuple(shape) if shape is not None else np.shape(low)
            super().__init__(shape, dtype, seed)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                    and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

        def sample(self):
            low = np.where(np.isfinite(self.low), self.low, -1.0)
            high = np.where(np.isfinite(self.high), self.high, 1.0)
            return self.np_random.uniform(low, high).astype(self.dtype)

        def __repr__(self):
            return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"

    class MultiBinary(Space):
        """Gymnasium's MultiBinary: an array of `n` zeros and ones (booleans)."""

        def __init__(self, n, seed=None):
            super().__init__((n,) if isinstance(n, int) else tuple(n), np.int8, seed)
            self.n = n

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.can_cast(x.dtype, np.int8)
                    and bool(np.all((x == 0) | (x == 1))))

        def sample(self):
            return self.np_random.integers(0, 2, self.shape, dtype=np.int8)

    class Dict(Space):
        """Gymnasium's Dict: a mapping of spaces."""

        def __init__(self, spaces, seed=None):
            super().__init__(None, None, seed)
            self.spaces = dict(spaces)

        def __getitem__(self, key):
            return self.spaces[key]

        def keys(self):
            return self.spaces.keys()

        def contains(self, x):
            return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                    and all(s.contains(x[k]) for k, s in self.spaces.items()))

        def sample(self):
            return {k: s.sample() for k, s in self.spaces.items()}

        def __repr__(self):
            return "Dict(" + ", ".join(f"{k!r}: {s}" for k, s in self.spaces.items()) + ")"


class PointCloud(Space):
    """A LiDAR scan: a 1-D array of any length with POINT_DTYPE."""

    def __init__(self, seed=None):
        super().__init__(None, POINT_DTYPE, seed)

    def contains(self, x):
        return isinstance(x, np.ndarray) and x.ndim == 1 and x.dtype == POINT_DTYPE

    def sample(self):
        points = np.zeros(self.np_random.integers(0, 100), dtype=POINT_DTYPE)
        for f in ("x", "y", "z"):
            points[f] = self.np_random.uniform(-50, 50, len(points))
        return points

    @property
    def is_np_flattenable(self):
        return False

    def __repr__(self):
        return "PointCloud()"
