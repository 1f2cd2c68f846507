"""The SUMO construction-site scenario: committed source files and the network built from them.

The scenario lives in ``fixtures/sumo/construction_site/`` as small plain-XML files:

- ``highway.nod.xml``, ``highway.edg.xml``, ``highway.con.xml``: a straight 2 km highway along +x,
  3 lanes of 3.2 m; the right lane (OpenDRIVE -3) ends at the closure near x = 1400 m, after which
  2 lanes continue through the construction site;
- ``traffic.rou.xml``: the ego car and the other vehicles (cars, a van, trucks).

The ``.net.xml`` is not committed: `build_network` runs the netconvert of the ``eclipse-sumo`` wheel
and caches the result under ``$SITU_CACHE_DIR`` (default ``$XDG_CACHE_HOME/situ`` or
``~/.cache/situ``), keyed by a hash of the source files and the netconvert version, so it is built
once per change. `RoadLayout` reads the built network (sumolib) and gives the OpenDRIVE view of it.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[3]
SCENARIO_DIR = REPO_ROOT / "fixtures" / "sumo" / "construction_site"

NET_SOURCES = ("highway.nod.xml", "highway.edg.xml", "highway.con.xml")
ROUTE_FILE = "traffic.rou.xml"
NET_FILE = "highway.net.xml"

# netconvert options; part of the cache key. Coordinates stay as written in the node file, so
# SUMO's cartesian x is the station along the road and y the lateral offset from the median.
NETCONVERT_OPTIONS = ("--offset.disable-normalization", "true", "--no-turnarounds", "true")


def sumo_home() -> str:
    """SUMO_HOME of the installed eclipse-sumo / sumo-data wheels (or the environment's)."""
    if os.environ.get("SUMO_HOME"):
        return os.environ["SUMO_HOME"]
    try:
        import sumo  # the eclipse-sumo wheel

        return str(sumo.SUMO_HOME)
    except (ImportError, AttributeError):
        pass
    try:
        import sumo_data

        return str(sumo_data.__path__[0])
    except ImportError as err:
        raise RuntimeError("SUMO is not installed: pip install eclipse-sumo libsumo sumolib") from err


def netconvert_binary() -> str:
    """Path of netconvert: the eclipse-sumo wheel's, else the one on PATH."""
    try:
        import sumo

        candidate = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
        if candidate.exists():
            return str(candidate)
    except (ImportError, AttributeError):
        pass
    found = shutil.which("netconvert")
    if not found:
        raise RuntimeError("netconvert not found: pip install eclipse-sumo")
    return found


def cache_root() -> Path:
    if os.environ.get("SITU_CACHE_DIR"):
        return Path(os.environ["SITU_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "situ"


def _sumo_env() -> dict[str, str]:
    env = dict(os.environ)
    env["SUMO_HOME"] = sumo_home()
    return env


def build_network(scenario_dir: Path | str = SCENARIO_DIR, cache_dir: Path | str | None = None) -> Path:
    """Build (or reuse) the scenario's ``.net.xml`` and return its path (see netconvert_cached)."""
    scenario_dir = Path(scenario_dir)
    inputs = ["--node-files", str(scenario_dir / NET_SOURCES[0]),
              "--edge-files", str(scenario_dir / NET_SOURCES[1]),
              "--connection-files", str(scenario_dir / NET_SOURCES[2])]
    key = [part for name in NET_SOURCES for part in (name.encode(), (scenario_dir / name).read_bytes())]
    return netconvert_cached(inputs, NETCONVERT_OPTIONS, key, "sumo-net", NET_FILE, cache_dir)


def netconvert_cached(inputs: list[str], options: list[str], key: list[bytes], prefix: str, net_name: str,
                      cache_dir: Path | str | None = None) -> Path:
    """Run netconvert on `inputs` (its input options) into the cache, or reuse an earlier run.

    The output directory name is a hash of the netconvert version, the options and `key` (the
    inputs' bytes), so an edited input triggers a rebuild. The build writes into a temporary
    directory first and renames it, so concurrent builds are safe. Raises RuntimeError with
    netconvert's messages when it fails."""
    binary = netconvert_binary()
    env = _sumo_env()
    version = subprocess.run([binary, "--version"], capture_output=True, text=True, env=env, check=True)
    digest = hashlib.sha256()
    digest.update(version.stdout.splitlines()[0].encode() if version.stdout else b"")
    digest.update(" ".join(options).encode())
    for part in key:
        digest.update(part)
    root = Path(cache_dir) if cache_dir is not None else cache_root()
    out_dir = root / f"{prefix}-{digest.hexdigest()[:16]}"
    net = out_dir / net_name
    if net.exists():
        return net
    root.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix="build-", dir=root))
    try:
        cmd = [binary, *inputs, *options, "--output-file", str(tmp / net_name)]
        done = subprocess.run(cmd, capture_output=True, text=True, env=env)
        if done.returncode != 0:
            raise RuntimeError(f"netconvert failed ({done.returncode}): {done.stderr.strip()}")
        try:
            os.replace(tmp, out_dir)
        except OSError:  # another process built it first
            if not net.exists():
                raise
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return net


@dataclass
class RoadLayout:
    """The OpenDRIVE view of the SUMO network.

    SUMO numbers the lanes of an edge 0..n-1 from the right; OpenDRIVE numbers the lanes right of
    the reference line (the median) -1 (leftmost) .. -n (rightmost), so SUMO index i of n is
    ``-(n - i)``. A lane of an internal (junction) edge gets the id of the lane it leads into.
    """

    lane_ids: dict[str, int] = field(default_factory=dict)  # SUMO lane id -> OpenDRIVE id
    lane_speed: dict[str, float] = field(default_factory=dict)  # SUMO lane id -> limit in m/s
    edge_lanes: dict[str, frozenset] = field(default_factory=dict)  # SUMO lane id -> ids of its edge
    lanes: list[int] = field(default_factory=list)  # OpenDRIVE ids, -1 first
    lane_ends: list[dict] = field(default_factory=list)  # [{"lane": -3, "x": station}]
    lane_width: float = 3.2

    @classmethod
    def from_net(cls, net_file: Path | str) -> "RoadLayout":
        import sumolib

        net = sumolib.net.readNet(str(net_file), withInternal=True)
        layout = cls()
        widths = set()
        internal: list = []
        for edge in net.getEdges(withInternal=True):
            lanes = edge.getLanes()
            if edge.getFunction() == "internal":
                internal.extend(lanes)
                continue
            n = len(lanes)
            siblings = frozenset(-(n - lane.getIndex()) for lane in lanes)
            for lane in lanes:
                layout.edge_lanes[lane.getID()] = siblings
                shape = lane.getShape()
                if any(abs(p[1] - shape[0][1]) > 1e-6 for p in shape):
                    raise ValueError(f"lane {lane.getID()} is not straight along x: the adapter needs a straight road")
                layout.lane_ids[lane.getID()] = -(n - lane.getIndex())
                layout.lane_speed[lane.getID()] = lane.getSpeed()
                widths.add(round(lane.getWidth(), 3))
        for lane in internal:  # a junction lane takes the id of the lane it leads into
            out = lane.getOutgoing()
            target = out[0].getToLane().getID() if out else None
            if target in layout.lane_ids:
                layout.lane_ids[lane.getID()] = layout.lane_ids[target]
                layout.lane_speed[lane.getID()] = lane.getSpeed()
                layout.edge_lanes[lane.getID()] = layout.edge_lanes[target]
        layout.lanes = sorted(set(layout.lane_ids.values()), reverse=True)
        layout.lane_width = widths.pop() if len(widths) == 1 else 3.2
        # A lane ends where a normal lane has no successor although its edge continues.
        for edge in net.getEdges(withInternal=False):
            if not edge.getOutgoing():
                continue  # the end of the road, not a lane end
            for lane in edge.getLanes():
                if not lane.getOutgoing():
                    x_end = round(lane.getShape()[-1][0], 3)
                    layout.lane_ends.append({"lane": layout.lane_ids[lane.getID()], "x": x_end})
        layout.lane_ends.sort(key=lambda e: (e["lane"], e["x"]))
        return layout

    def lane_at(self, sumo_lane: str, y: float) -> int | None:
        """The OpenDRIVE lane of a vehicle on SUMO lane `sumo_lane` whose centre is at lateral offset y.

        SUMO switches a vehicle's lane during a lane change when its front crosses the lane border;
        the record gives the lane that holds the vehicle centre, so that ``lane`` and ``y`` agree. It
        is SUMO's lane unless the centre lies on a neighbouring lane of the same edge.
        """
        lane = self.lane_ids.get(sumo_lane)
        if lane is None:
            return None
        band = -(int(-y // self.lane_width) + 1)  # -1 for 0 > y >= -w, -2 below, ...
        if band != lane and abs(band - lane) == 1 and band in self.edge_lanes.get(sumo_lane, ()):
            return band
        return lane

    def road_record(self) -> dict:
        """The optional first line of a scenario (docs/FORMATS.md)."""
        return {"road": {"lanes": list(self.lanes), "lane_ends": [dict(e) for e in self.lane_ends]}}
