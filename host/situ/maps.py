"""Map coordinates: project positions on an OpenDRIVE map or a SUMO network onto the ego car's route.

A recording whose road line names a map (``{"road": {"map": "maps/x.xodr"}}``, docs/FORMATS.md
"Input in map coordinates") gives positions, headings and velocities in the map's Cartesian frame.
This module turns them into the road-aligned records the KB already understands (maps are a host
concern at the source boundary; the KB never sees map coordinates):

- `network_file`: an OpenDRIVE map is converted to a SUMO network by the netconvert of the
  eclipse-sumo wheel, cached under ``~/.cache/situ`` (``$SITU_CACHE_DIR``) by a hash of the map, the
  options and the netconvert version. The options (`NETCONVERT_OPTIONS`) keep the map's own
  coordinates (``--offset.disable-normalization``), write each lane's OpenDRIVE origin as the lane
  parameter ``origId`` = ``"<road id>_<lane id>"`` (``--output.original-names``; without it the lane
  ids are lost), import the shapes of the junctions' connecting roads (``--opendrive.internal-shapes``)
  and build no turnarounds. netconvert names the edge of the right-hand lanes (negative ids) of road
  R ``-R`` and of its left-hand lanes ``R``, with ``#k`` for its k-th lane section when it has more
  than one (``-1#2``); SUMO numbers an edge's lanes 0.. from the right. Only driving lanes are
  imported (``--opendrive.import-all-lanes`` would add shoulders, borders, ...; vehicles there are
  reported as off the map). A ``.net.xml`` is used as it is; without ``origId`` its lane ids are
  SUMO index i of n -> -(n - i).
- `RoadNetwork`: the lanes of the network, cut into short segments under a grid index, and
  `RoadNetwork.locate`, vectorised with numpy: the lane of each point (the nearest lane whose heading
  agrees with the vehicle's yaw), its distance along the lane, lateral offset and the lane heading.
- `Route`: the ego car's route, the chain of edges it drives (found from all ego positions of the
  recording), extended ahead and behind along the main continuation. Stations run along it from its
  start, across lane sections and junctions (a junction counts with the length of its connecting
  lanes), so ahead/behind and gaps stay right through a merge. The roads that feed into the route
  (an on-ramp) get stations counted back from where they join. Lanes are followed from edge to edge
  by the lane connections: a lane keeps its id along the route; the ids are the OpenDRIVE ids of the
  road the ego car starts on, as they are, and a lane that joins later takes the id it has there if
  that fits the order of the lanes, else the next id outward (as kb/domain/lanes.lp orders them).
  When the ego car drives against that road's reference line (its lanes have positive ids), the
  road line says so (``"driving": "against_reference_line"``) and the lanes are ordered mirrored,
  as the KB then orders them: lane 1 is next to the reference line on the driver's left, 2 right of
  1, -1 left of 1; lateral positions (`y`, to the driver's left) follow the same order.
  A lane that stops while the route goes on (a lane drop, the end of an acceleration lane, an exit
  lane at a split) is a lane end at the station where it stops.
- `MapProjection.project`: one frame record in map coordinates -> the record in road coordinates,
  plus the vehicles it left out (off the map, on the opposite carriageway, off the ego car's route)
  and the given lanes that disagree with the map, each a `MapWarning` naming the frame and vehicle.

`situ.sources.maps.MapRecords` reads a recording through it; `bench_projection` measures it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

#: netconvert options for an OpenDRIVE map (part of the cache key; see the module doc).
NETCONVERT_OPTIONS = ("--offset.disable-normalization", "true", "--output.original-names", "true",
                      "--opendrive.internal-shapes", "true", "--no-turnarounds", "true")

SEGMENT = 2.0          # m: lane shapes are cut into segments at most this long
CELL = 4.0             # m: grid cell of the index
OFF_MAP = 1.0          # m: a point farther than this outside every lane is off the map
EXTEND = 2000.0        # m: the route is extended this far ahead and behind the ego car's drive
FEED = 500.0           # m: roads that feed into the route are followed back this far


class MapError(ValueError):
    """A map that cannot be read or converted."""


# ---------------------------------------------------------------------------
# The network file

def network_file(map_path: str | Path, cache_dir: str | Path | None = None) -> Path:
    """The SUMO network of a map: a ``.net.xml`` as it is, an OpenDRIVE ``.xodr`` converted by
    netconvert and cached by a hash of its bytes, the options and the netconvert version."""
    from .sim.scenario import netconvert_cached

    path = Path(map_path)
    if not path.is_file():
        raise MapError(f"map {path}: no such file")
    name = path.name.lower()
    if name.endswith(".net.xml") or name.endswith(".net.xml.gz"):
        return path
    if not name.endswith(".xodr"):
        raise MapError(f"map {path}: expected an OpenDRIVE file (.xodr) or a SUMO network (.net.xml)")
    try:
        return netconvert_cached(["--opendrive-files", str(path.resolve())], NETCONVERT_OPTIONS, [path.read_bytes()],
                                 "map", path.name[:-5] + ".net.xml", cache_dir)
    except RuntimeError as err:
        raise MapError(f"map {path}: {err}") from None


# ---------------------------------------------------------------------------
# The network and its index

@dataclass
class LaneInfo:
    sumo_id: str
    edge: str                 # its edge (for an internal lane: the internal edge)
    index: int                # SUMO index (0 = rightmost)
    internal: bool
    odr: int                  # OpenDRIVE id on its road (SUMO-derived without origId)
    road: str                 # OpenDRIVE road id ("" without origId)
    width: float
    length: float             # SUMO length (positions along the lane are in these units)
    shape_length: float       # geometric length of its shape
    from_edge: str = ""       # internal lanes: the connection's edges
    to_edge: str = ""
    relabelled: bool = False  # the id comes from the lane's position (see _check_labels)


class RoadNetwork:
    """A SUMO network (sumolib) with a grid index over its lane shapes."""

    def __init__(self, net_file: str | Path):
        import sumolib

        self.file = Path(net_file)
        self.net = sumolib.net.readNet(str(net_file), withInternal=True)
        self.lanes: list[LaneInfo] = []
        self.lane_index: dict[str, int] = {}
        seg_a, seg_d, seg_len, seg_cum, seg_lane = [], [], [], [], []
        for edge in self.net.getEdges(withInternal=True):
            internal = edge.getFunction() == "internal"
            n = len(edge.getLanes())
            edge_infos: list[LaneInfo] = []
            for lane in edge.getLanes():
                orig = lane.getParam("origId") if hasattr(lane, "getParam") else None
                road, odr = "", -(n - lane.getIndex())
                if orig and "_" in orig:
                    road, _, lane_id = orig.rpartition("_")
                    try:
                        odr = int(lane_id)
                    except ValueError:
                        road = ""
                shape = np.asarray(lane.getShape(), dtype=float)[:, :2]
                pts = _densify(shape, SEGMENT)
                d = np.diff(pts, axis=0)
                lengths = np.hypot(d[:, 0], d[:, 1])
                keep = lengths > 1e-9
                a, d, lengths = pts[:-1][keep], d[keep], lengths[keep]
                if not len(lengths):
                    continue
                cum = np.concatenate(([0.0], np.cumsum(lengths)[:-1]))
                info = LaneInfo(lane.getID(), edge.getID(), lane.getIndex(), internal, odr, road,
                                lane.getWidth(), lane.getLength(), float(lengths.sum()))
                if internal:
                    for conn in _via_connections(self.net, lane.getID()):
                        info.from_edge, info.to_edge = conn
                k = len(self.lanes)
                edge_infos.append(info)
                self.lane_index[lane.getID()] = k
                self.lanes.append(info)
                seg_a.append(a)
                seg_d.append(d / lengths[:, None])
                seg_len.append(lengths)
                seg_cum.append(cum)
                seg_lane.append(np.full(len(lengths), k))
            _check_labels(edge_infos)
        if not self.lanes:
            raise MapError(f"map {net_file}: no lanes")
        self.seg_a = np.concatenate(seg_a)
        self.seg_d = np.concatenate(seg_d)
        self.seg_len = np.concatenate(seg_len)
        self.seg_cum = np.concatenate(seg_cum)
        self.seg_lane = np.concatenate(seg_lane).astype(np.int64)
        self.lane_width = np.array([x.width for x in self.lanes])
        self.lane_internal = np.array([x.internal for x in self.lanes])
        self.seg_halfwidth = self.lane_width[self.seg_lane] / 2
        self._build_grid()

    # -- the grid: for each cell near a lane, the segments that could hold a point in it ------------
    def _build_grid(self) -> None:
        margin = float(self.seg_halfwidth.max()) + OFF_MAP + 0.01
        b = self.seg_a + self.seg_d * self.seg_len[:, None]
        lo = np.minimum(self.seg_a, b) - margin
        hi = np.maximum(self.seg_a, b) + margin
        self.origin = lo.min(axis=0)
        clo = np.floor((lo - self.origin) / CELL).astype(np.int64)
        chi = np.floor((hi - self.origin) / CELL).astype(np.int64)
        self.stride = int(chi[:, 1].max()) + 2
        keys, segs = [], []
        for s in range(len(self.seg_len)):
            xs = np.arange(clo[s, 0], chi[s, 0] + 1)
            ys = np.arange(clo[s, 1], chi[s, 1] + 1)
            k = (xs[:, None] * self.stride + ys[None, :]).ravel()
            keys.append(k)
            segs.append(np.full(len(k), s))
        keys = np.concatenate(keys)
        segs = np.concatenate(segs)
        order = np.lexsort((segs, keys))
        keys, segs = keys[order], segs[order]
        self.cell_keys, starts, counts = np.unique(keys, return_index=True, return_counts=True)
        # CSR: the candidates of cell r are cell_segs[cell_start[r]:cell_start[r] + cell_count[r]];
        # the last row (no cell) has one: a sentinel segment far away from everything
        sentinel = len(self.seg_len)
        self.seg_a = np.vstack([self.seg_a, [[1e12, 1e12]]])
        self.seg_d = np.vstack([self.seg_d, [[1.0, 0.0]]])
        self.seg_len = np.append(self.seg_len, 1.0)
        self.seg_cum = np.append(self.seg_cum, 0.0)
        self.seg_lane = np.append(self.seg_lane, 0)
        self.seg_halfwidth = np.append(self.seg_halfwidth, 0.0)
        self.seg_internal = self.lane_internal[self.seg_lane].astype(float)
        self.cell_segs = np.append(segs, sentinel)
        self.cell_start = np.append(starts, len(segs))
        self.cell_count = np.append(counts, 1)
        self.no_cell = len(self.cell_keys)

    def locate(self, xy: np.ndarray, yaw: np.ndarray | None = None, allowed: np.ndarray | None = None):
        """For each point: (lane index or -1 off the map, distance along the lane in SUMO length
        units, lateral offset (m, left positive), lane heading (rad), distance outside the lane (m)).

        Among the lanes near a point the one chosen holds it (or is nearest), has a heading that
        agrees with `yaw` (when given) and is a normal lane rather than a junction's; `allowed`
        (a boolean per lane) restricts the choice."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        n = len(xy)
        cells = np.floor((xy - self.origin) / CELL).astype(np.int64)
        keys = cells[:, 0] * self.stride + cells[:, 1]
        row = np.minimum(np.searchsorted(self.cell_keys, keys), self.no_cell - 1)
        found = (self.cell_keys[row] == keys) & (cells >= 0).all(axis=1)
        row = np.where(found, row, self.no_cell)
        counts = self.cell_count[row]
        offsets = np.zeros(n, dtype=np.int64)
        np.cumsum(counts[:-1], out=offsets[1:])
        owner = np.repeat(np.arange(n), counts)
        flat = self.cell_start[row][owner] + (np.arange(len(owner)) - offsets[owner])
        c = self.cell_segs[flat]
        p = xy[owner]
        a = self.seg_a[c]
        d = self.seg_d[c]
        rx, ry = p[:, 0] - a[:, 0], p[:, 1] - a[:, 1]
        dx, dy = d[:, 0], d[:, 1]
        t = np.clip(rx * dx + ry * dy, 0.0, self.seg_len[c])
        ox, oy = rx - dx * t, ry - dy * t
        dist = np.sqrt(ox * ox + oy * oy)
        outside = np.maximum(dist - self.seg_halfwidth[c], 0.0)
        score = outside * 10.0 + dist * 0.01 + self.seg_internal[c] * 0.5
        if yaw is not None:
            yaw = np.asarray(yaw, dtype=float).reshape(-1)
            score += (1.0 - (np.cos(yaw)[owner] * dx + np.sin(yaw)[owner] * dy)) * 2.0
        if allowed is not None:
            score[~allowed[self.seg_lane[c]]] = np.inf
        # the best candidate of each point (its candidates are contiguous)
        best_score = np.minimum.reduceat(score, offsets)
        hit = np.flatnonzero(score == best_score[owner])
        first = np.unique(owner[hit], return_index=True)[1]
        pick = np.full(n, -1, dtype=np.int64)
        pick[owner[hit[first]]] = hit[first]
        pick = np.where(pick >= 0, pick, offsets)
        seg = c[pick]
        ok = np.isfinite(best_score) & (outside[pick] <= OFF_MAP)
        lane = np.where(ok, self.seg_lane[seg], -1)
        lateral = dx[pick] * ry[pick] - dy[pick] * rx[pick]
        s = (self.seg_cum[seg] + t[pick]) * self._scale[self.seg_lane[seg]]
        heading = np.arctan2(dy[pick], dx[pick])
        return lane, s, lateral, heading, np.where(ok, outside[pick], np.inf)

    @property
    def _scale(self) -> np.ndarray:
        scale = getattr(self, "_scale_cache", None)
        if scale is None:
            scale = np.array([x.length / x.shape_length if x.shape_length > 0 else 1.0 for x in self.lanes])
            self._scale_cache = scale
        return scale

    def edge(self, edge_id: str):
        return self.net.getEdge(edge_id)

    def outline(self) -> list[list[tuple[float, float]]]:
        """The lane shapes of the normal lanes (for drawing the road): one polyline per lane."""
        return [[tuple(p[:2]) for p in self.net.getLane(x.sumo_id).getShape()]
                for x in self.lanes if not x.internal]


def _check_labels(infos: list[LaneInfo]) -> None:
    """Make the OpenDRIVE ids of an edge's lanes agree with their order across the edge.

    On an edge of lanes driven along the reference line (negative ids) the id grows from the right
    lane (SUMO index 0) to the left; against it (positive ids), it falls. netconvert 1.2x labels the
    left-hand lanes of an OpenDRIVE road (positive ids) in the reverse order of its geometry (in
    highway_merge_split.xodr the lane labelled ``5_1`` is the outer one); where the labels disagree
    with the order of the lanes, the id is taken from the position: n - index (with the labels' sign)."""
    lanes = sorted(infos, key=lambda x: x.index)
    ids = [x.odr for x in lanes]
    if not ids or not (all(i < 0 for i in ids) or all(i > 0 for i in ids)):
        return
    sign = -1 if ids[0] < 0 else 1
    along = [-sign * i for i in ids]          # as if driven along the reference line: -n .. -1
    if all(a < b for a, b in zip(along, along[1:])):
        return
    n = len(lanes)
    for x in lanes:
        x.odr = sign * (n - x.index)
        x.relabelled = True


def _densify(shape: np.ndarray, step: float) -> np.ndarray:
    out = [shape[0]]
    for p, q in zip(shape[:-1], shape[1:]):
        n = max(1, int(math.ceil(math.hypot(*(q - p)) / step)))
        for k in range(1, n + 1):
            out.append(p + (q - p) * (k / n))
    return np.asarray(out)


def _via_connections(net, lane_id: str) -> list[tuple[str, str]]:
    found = getattr(net, "_situ_via", None)
    if found is None:
        found = {}
        for edge in net.getEdges(withInternal=False):
            for lane in edge.getLanes():
                for conn in lane.getOutgoing():
                    via = conn.getViaLaneID()
                    if via:
                        found.setdefault(via, []).append((edge.getID(), conn.getTo().getID()))
        net._situ_via = found
    return found.get(lane_id, [])


# ---------------------------------------------------------------------------
# The ego car's route

def _lat(lane: int, against: bool = False) -> int:
    """kb/domain/lanes.lp lateral/2, the lanes from right to left as the driver sees them: along the
    reference line -2 -> -2, -1 -> -1, 1 -> 0, 2 -> 1; against it (`against`) mirrored: 2 -> -2,
    1 -> -1, -1 -> 0, -2 -> 1."""
    if against:
        lane = -lane
    return lane if lane < 0 else lane - 1


def _unlat(i: int, against: bool = False) -> int:
    """The lane of lateral index i (the inverse of _lat)."""
    lane = i if i < 0 else i + 1
    return -lane if against else lane


@dataclass
class LaneEndInfo:
    lane: int
    x: float


@dataclass
class Route:
    """Stations and lane ids along the ego car's route, per lane of the network."""
    edges: list[str]
    starts: list[float]                              # station of each route edge's start
    chain: np.ndarray                                 # per network lane: route lane id, 0 = not on it
    station0: np.ndarray                              # per lane: station at its start
    scale: np.ndarray                                 # per lane: station per SUMO length unit
    centre: np.ndarray                                # per lane: lateral position of its centre (m)
    opposite: np.ndarray                              # per lane: the opposite carriageway of the route
    lanes: list[int] = field(default_factory=list)
    lane_ends: list[LaneEndInfo] = field(default_factory=list)
    against_reference_line: bool = False              # the ego car's first road is driven against it

    def road_record(self) -> dict:
        """The road line of the route; with ``"driving": "against_reference_line"`` when the ego car
        drives against the reference line of the road it starts on."""
        road = {"lanes": sorted(self.lanes, key=lambda lane: _lat(lane, self.against_reference_line),
                                reverse=True),
                "lane_ends": [{"lane": e.lane, "x": round(e.x, 3)} for e in self.lane_ends]}
        if self.against_reference_line:
            road["driving"] = "against_reference_line"
        return {"road": road}


def _connections(edge_a, edge_b) -> list[tuple[int, int, str]]:
    """(from lane index, to lane index, via lane id) of the connections from edge a to edge b."""
    out = []
    for lane in edge_a.getLanes():
        for conn in lane.getOutgoing():
            if conn.getTo() is edge_b:
                out.append((lane.getIndex(), conn.getToLane().getIndex(), conn.getViaLaneID() or ""))
    return out


def _main_next(edge, forward: bool):
    """The main continuation of an edge: the neighbour edge with the most lane connections."""
    best, best_n = None, 0
    neighbours = edge.getOutgoing() if forward else edge.getIncoming()
    for other in neighbours:
        if other.getFunction() == "internal":
            continue
        n = len(_connections(edge, other) if forward else _connections(other, edge))
        if n > best_n:
            best, best_n = other, n
    return best


def _path(net, a, b, limit: int = 8) -> list | None:
    """The edges after a up to b (breadth-first over successors), or None."""
    frontier = [(a, [])]
    seen = {a.getID()}
    for _ in range(limit):
        nxt = []
        for e, path in frontier:
            for o in e.getOutgoing():
                if o.getFunction() == "internal" or o.getID() in seen:
                    continue
                if o is b:
                    return path + [o]
                seen.add(o.getID())
                nxt.append((o, path + [o]))
        frontier = nxt
    return None


def build_route(network: RoadNetwork, ego_edges: Sequence[str]) -> Route:
    """The route through the edges the ego car visits (in order), extended ahead and behind."""
    net = network.net
    visited: list = []
    for eid in ego_edges:
        e = net.getEdge(eid)
        if visited and e is visited[-1]:
            continue
        if visited and any(e is v for v in visited):
            continue
        if visited:
            link = _path(net, visited[-1], e)
            if link is None:
                continue               # a jump (noise, another carriageway): not on the route
            visited.extend(link)
        else:
            visited.append(e)
    if not visited:
        raise MapError("the ego car is on no lane of the map")
    first_visited = visited[0]
    route = list(visited)
    ids = {e.getID() for e in route}
    length = 0.0
    while length < EXTEND:                             # ahead
        nxt = _main_next(route[-1], True)
        if nxt is None or nxt.getID() in ids:
            break
        route.append(nxt)
        ids.add(nxt.getID())
        length += nxt.getLength()
    length = 0.0
    while length < EXTEND:                             # behind
        prev = _main_next(route[0], False)
        if prev is None or prev.getID() in ids:
            break
        route.insert(0, prev)
        ids.add(prev.getID())
        length += prev.getLength()

    nl = len(network.lanes)
    chain = np.zeros(nl, dtype=np.int64)
    station0 = np.zeros(nl)
    scale = np.ones(nl)
    centre = np.zeros(nl)
    li = network.lane_index

    # stations of the route edges: a junction counts with the mean length of its connecting lanes
    starts, gaps = [0.0], []
    for a, b in zip(route[:-1], route[1:]):
        vias = [v for _, _, v in _connections(a, b) if v]
        gap = float(np.mean([net.getLane(v).getLength() for v in vias])) if vias else 0.0
        gaps.append(gap)
        starts.append(starts[-1] + a.getLength() + gap)

    # lane ids: the ego car's first edge gives them, then lanes are followed edge to edge
    k0 = next(k for k, e in enumerate(route) if e is first_visited)
    e0 = route[k0]
    odr0 = [network.lanes[li[lane.getID()]].odr for lane in e0.getLanes()]
    # driven against the reference line: its lanes have positive ids (an edge holds the lanes of one
    # side of its road); the ids stay as they are, their lateral order is mirrored (_lat)
    against = all(x > 0 for x in odr0)

    def desired(lane) -> int:
        return network.lanes[li[lane.getID()]].odr

    ids_of: list[dict[int, int]] = [dict() for _ in route]   # per route edge: lane index -> id
    ids_of[k0] = {lane.getIndex(): desired(lane) for lane in e0.getLanes()}
    ends: list[LaneEndInfo] = []

    def fill(k: int) -> None:
        """Give the lanes of route edge k without an id one that fits the lanes next to them."""
        edge = route[k]
        known = ids_of[k]
        lanes = sorted(edge.getLanes(), key=lambda x: x.getIndex())
        for lane in lanes:
            i = lane.getIndex()
            if i in known:
                continue
            want = desired(lane)
            right = max((j for j in known if j < i), default=None)
            left = min((j for j in known if j > i), default=None)
            fits = (want not in known.values()
                    and (right is None or _lat(want, against) > _lat(known[right], against))
                    and (left is None or _lat(want, against) < _lat(known[left], against)))
            if fits:
                known[i] = want
        for _ in range(len(lanes)):                       # the rest next to a known neighbour
            for lane in lanes:
                i = lane.getIndex()
                if i in known:
                    continue
                if i + 1 in known:
                    known[i] = _unlat(_lat(known[i + 1], against) - 1, against)
                elif i - 1 in known:
                    known[i] = _unlat(_lat(known[i - 1], against) + 1, against)
        for lane in lanes:
            known.setdefault(lane.getIndex(), desired(lane))

    def step(k_from: int, k_to: int) -> None:
        """Carry the ids from route edge k_from to its neighbour k_to (ahead or behind)."""
        forward = k_to > k_from
        a, b = (route[k_from], route[k_to]) if forward else (route[k_to], route[k_from])
        conns = _connections(a, b)
        src = ids_of[k_from]
        dst = ids_of[k_to]
        taken: set[int] = set()
        # pairs (known lane, new lane): prefer a pair where the new lane's own id is the known id
        pairs = [((fi, ti) if forward else (ti, fi)) for fi, ti, _ in conns]
        target_edge = route[k_to]
        pairs.sort(key=lambda p: (desired(target_edge.getLanes()[p[1]]) != src.get(p[0]), p))
        for known_i, new_i in pairs:
            if known_i in src and new_i not in dst and src[known_i] not in taken:
                dst[new_i] = src[known_i]
                taken.add(src[known_i])
        fill(k_to)
        if forward:   # known lanes that do not go on: they end where edge a ends
            going_on = {fi for fi, _, _ in conns}
            for i, lane_id in src.items():
                if i not in going_on:
                    ends.append(LaneEndInfo(lane_id, starts[k_from] + a.getLength()))
        else:         # new lanes (behind) that do not reach edge b end where their edge ends
            reaching = {fi for fi, _, _ in conns}
            for i, lane_id in dst.items():
                if i not in reaching:
                    ends.append(LaneEndInfo(lane_id, starts[k_to] + a.getLength()))
            # two lanes into one: the one that did not get the id ends too
            for fi, ti, _ in conns:
                if dst.get(fi) is not None and src.get(ti) != dst[fi] and \
                        all(src.get(t2) != dst[fi] for f2, t2, _ in conns if f2 == fi):
                    ends.append(LaneEndInfo(dst[fi], starts[k_to] + a.getLength()))

    for k in range(k0 + 1, len(route)):
        step(k - 1, k)
    for k in range(k0 - 1, -1, -1):
        step(k + 1, k)

    # per network lane: route lanes, their junction lanes, the roads feeding in
    for k, edge in enumerate(route):
        widths = {lane.getIndex(): lane.getWidth() for lane in edge.getLanes()}
        for lane in edge.getLanes():
            x = li.get(lane.getID())
            if x is None:
                continue
            chain[x] = ids_of[k][lane.getIndex()]
            station0[x] = starts[k]
            scale[x] = 1.0
            centre[x] = _centre(ids_of[k], widths, lane.getIndex(), against)
    # a junction lane between two route edges: the id and the centre of the lane it leads into
    # (after the loop above, which gives the centres of every route edge's lanes)
    for k, edge in enumerate(route[:-1]):
        gap = gaps[k]
        for fi, ti, via in _connections(edge, route[k + 1]):
            x = li.get(via)
            if x is None:
                continue
            info = network.lanes[x]
            chain[x] = ids_of[k + 1][ti]
            station0[x] = starts[k] + edge.getLength()
            scale[x] = gap / info.length if info.length > 0 else 1.0
            target = li.get(route[k + 1].getLanes()[ti].getID())
            centre[x] = centre[target] if target is not None else 0.0
    on_route = {e.getID() for e in route}
    feeders = []
    for k, edge in enumerate(route):
        for other in edge.getIncoming():
            if other.getFunction() != "internal" and other.getID() not in on_route:
                feeders.append((other, edge, k, 0.0))
    seen_feed = set(on_route)
    while feeders:
        f, into, k, depth = feeders.pop()
        if f.getID() in seen_feed or depth > FEED:
            continue
        seen_feed.add(f.getID())
        join = None
        for fi, ti, via in _connections(f, into):
            target = into.getLanes()[ti].getID()
            t = li.get(target)
            if t is None or chain[t] == 0:
                continue
            v = li.get(via) if via else None
            via_len = network.lanes[v].length if v is not None else 0.0
            start_into = station0[t]
            fl = li.get(f.getLanes()[fi].getID())
            if v is not None:
                chain[v], station0[v], scale[v], centre[v] = chain[t], start_into - via_len, 1.0, centre[t]
            if fl is not None and chain[fl] == 0:
                chain[fl], station0[fl], scale[fl], centre[fl] = chain[t], start_into - via_len - f.getLength(), 1.0, centre[t]
            join = start_into - via_len - f.getLength()
        if join is None:
            continue
        for other in f.getIncoming():   # the roads feeding the feeder chain on from its lanes
            if other.getFunction() != "internal" and other.getID() not in seen_feed:
                feeders.append((other, f, k, depth + f.getLength()))

    # the opposite carriageway: edges running from a route edge's end node to its start node
    opposite = np.zeros(nl, dtype=bool)
    ends_of = {(e.getToNode().getID(), e.getFromNode().getID()) for e in route}
    for x, info in enumerate(network.lanes):
        if chain[x] != 0:
            continue
        eid = info.from_edge if info.internal and info.from_edge else info.edge
        try:
            e = net.getEdge(eid)
        except KeyError:
            continue
        if (e.getFromNode().getID(), e.getToNode().getID()) in ends_of:
            opposite[x] = True

    lanes = sorted({int(v) for v in chain if v != 0} | {e.lane for e in ends}, reverse=True)
    ends = sorted({(e.lane, round(e.x, 3)) for e in ends})
    return Route(edges=[e.getID() for e in route], starts=starts, chain=chain, station0=station0, scale=scale,
                 centre=centre, opposite=opposite, lanes=lanes,
                 lane_ends=[LaneEndInfo(lane, x) for lane, x in ends], against_reference_line=against)


def _centre(ids: dict[int, int], widths: dict[int, float], index: int, against: bool = False) -> float:
    """Lateral position (m, to the driver's left positive) of a lane's centre: the boundary between
    lanes -1 and 1 (the reference line) is 0, the lanes' widths are summed outward from it in the
    driver's order of the lanes (`_lat`: mirrored when driving against the reference line)."""
    mine = _lat(ids[index], against)
    if mine < 0:
        inner = sum(widths[i] for i, v in ids.items() if mine < _lat(v, against) < 0)
        return -(inner + widths[index] / 2)
    inner = sum(widths[i] for i, v in ids.items() if 0 <= _lat(v, against) < mine)
    return inner + widths[index] / 2


# ---------------------------------------------------------------------------
# Projecting frames

@dataclass(frozen=True)
class MapWarning:
    frame: int
    id: str
    kind: str        # "off_map", "opposite_carriageway", "off_route", "lane_disagrees"
    text: str

    def __str__(self) -> str:
        return f"frame {self.frame}: {self.text}"


def _pose(obj) -> tuple[float, float, float] | None:
    """(x, y, yaw) of an ego/vehicle object of a record, None when malformed."""
    try:
        p, o = obj["position"], obj["orientation"]
        x, y, yaw = float(p[0]), float(p[1]), float(o[2])
    except (KeyError, TypeError, IndexError, ValueError):
        return None
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(yaw)):
        return None
    return x, y, yaw


_NO_VECTOR = (0.0, 0.0)


def _vec2(value) -> tuple[float, float]:
    """(x, y) of a 3-vector of numbers, else _NO_VECTOR (the field is then left as it is)."""
    if isinstance(value, list) and len(value) == 3:
        x, y = value[0], value[1]
        if type(x) in (int, float) and type(y) in (int, float) and type(value[2]) in (int, float):
            return (x, y)
    return _NO_VECTOR


class MapProjection:
    """Frames in map coordinates -> road-aligned frames along the ego car's route."""

    def __init__(self, network: RoadNetwork, route: Route):
        self.network = network
        self.route = route
        self.on_route = route.chain != 0

    @classmethod
    def for_drive(cls, network: RoadNetwork, ego_poses: Iterable[tuple[float, float, float]]) -> "MapProjection":
        """The projection for a drive: the route through every ego pose (x, y, yaw) in order."""
        poses = np.asarray(list(ego_poses), dtype=float).reshape(-1, 3)
        if not len(poses):
            raise MapError("no ego position to find the ego car's route from")
        lane, *_ = network.locate(poses[:, :2], poses[:, 2])
        edges = [network.lanes[k].edge for k in lane if k >= 0 and not network.lanes[k].internal]
        if not edges:
            raise MapError(f"the ego car is on no lane of the map (first position {tuple(poses[0, :2])})")
        return cls(network, build_route(network, edges))

    def road_record(self) -> dict:
        return self.route.road_record()

    def project(self, record: dict, index: int) -> tuple[dict, list[MapWarning]]:
        """The record in road coordinates and what it left out or found wrong. A record that is not
        a well-formed frame comes back as it is (parse_frame reports it); an ego car off the route
        raises ValueError. The input record is not changed."""
        ego = record.get("ego") if isinstance(record, dict) else None
        vehicles = record.get("vehicles") if isinstance(record, dict) else None
        ego_pose = _pose(ego) if isinstance(ego, dict) else None
        if ego_pose is None or not isinstance(vehicles, list):
            return record, []
        poses = [ego_pose]
        vels = [_vec2(ego.get("velocities"))]
        accs = [(0.0, 0.0)]
        good = []
        for k, v in enumerate(vehicles):
            pose = _pose(v) if isinstance(v, dict) else None
            if pose is not None:
                poses.append(pose)
                vels.append(_vec2(v.get("velocities")))
                accs.append(_vec2(v.get("acceleration")))
                good.append(k)
        arr = np.array(poses)
        net, route = self.network, self.route
        e_lane, e_s, e_lat, e_head, _ = net.locate(arr[:1, :2], arr[:1, 2], allowed=self.on_route)
        if e_lane[0] < 0:
            raise ValueError(f"the ego car at ({ego_pose[0]:.2f}, {ego_pose[1]:.2f}) is on no lane of its "
                             f"route ({', '.join(route.edges[:3])}{', ...' if len(route.edges) > 3 else ''})")
        lane, s, lat, head, _ = net.locate(arr[1:, :2], arr[1:, 2])
        lane = np.concatenate((e_lane, lane))
        head = np.concatenate((e_head, head))
        safe = np.maximum(lane, 0)
        chain = np.where(lane >= 0, route.chain[safe], 0)
        station = (route.station0[safe] + np.concatenate((e_s, s)) * route.scale[safe]).tolist()
        y = (route.centre[safe] + np.concatenate((e_lat, lat))).tolist()
        cos, sin = np.cos(head), np.sin(head)
        vel, acc = np.array(vels), np.array(accs)
        v_along = (cos * vel[:, 0] + sin * vel[:, 1]).tolist()
        v_across = (cos * vel[:, 1] - sin * vel[:, 0]).tolist()
        a_along = (cos * acc[:, 0] + sin * acc[:, 1]).tolist()
        a_across = (cos * acc[:, 1] - sin * acc[:, 0]).tolist()
        yaw = ((arr[:, 2] - head + math.pi) % (2 * math.pi) - math.pi).tolist()
        lanes = lane.tolist()
        chains = chain.tolist()
        odr = self._odr
        warnings: list[MapWarning] = []
        out = dict(record)

        def place(obj, j, lane_key):
            o = dict(obj)
            p = obj["position"]
            o["position"] = [station[j], y[j], p[2] if len(p) > 2 else 0.0]
            r = obj["orientation"]
            o["orientation"] = [r[0], r[1], yaw[j]]
            vv = obj.get("velocities")
            if vels[j] is not _NO_VECTOR:
                o["velocities"] = [v_along[j], v_across[j], vv[2]]
            if j and accs[j] is not _NO_VECTOR:
                o["acceleration"] = [a_along[j], a_across[j], obj["acceleration"][2]]
            given = obj.get(lane_key)
            if given is not None and given != odr[lanes[j]]:
                self._disagrees(obj, lane_key, given, lanes[j], index, warnings, j == 0)
            o[lane_key] = chains[j]
            return o

        out["ego"] = place(ego, 0, "current_lane")
        kept = []
        for j, k in enumerate(good, start=1):
            v = vehicles[k]
            if chains[j] == 0:
                self._left_out(v, lanes[j], poses[j], index, warnings)
                continue
            kept.append(place(v, j, "lane"))
        if len(good) < len(vehicles):          # malformed vehicles stay as they are (parse_frame reports them)
            taken = set(good)
            kept.extend(v for k, v in enumerate(vehicles) if k not in taken)
        out["vehicles"] = kept
        gaze = record.get("gaze")
        if isinstance(gaze, dict):
            out["gaze"] = self._gaze(gaze, ego_pose, station[0], y[0], float(head[0]))
        return out, warnings

    @property
    def _odr(self) -> list[int]:
        odr = getattr(self, "_odr_cache", None)
        if odr is None:
            odr = self._odr_cache = [x.odr for x in self.network.lanes]
        return odr

    def _left_out(self, v: dict, lane: int, pose, index: int, warnings: list) -> None:
        vid = str(v.get("ID", "?"))
        if lane < 0:
            warnings.append(MapWarning(index, vid, "off_map", f"vehicle {vid} at ({pose[0]:.2f}, {pose[1]:.2f}) "
                                                              f"is off the map (on no lane); left out"))
        elif self.route.opposite[lane]:
            warnings.append(MapWarning(index, vid, "opposite_carriageway",
                                       f"vehicle {vid} is on the opposite carriageway (lane "
                                       f"{self.network.lanes[lane].sumo_id}); left out"))
        else:
            warnings.append(MapWarning(index, vid, "off_route",
                                       f"vehicle {vid} is on lane {self.network.lanes[lane].sumo_id}, off the "
                                       f"ego car's route; left out"))

    def _disagrees(self, obj: dict, lane_key: str, given, lane: int, index: int, warnings: list, is_ego: bool):
        info = self.network.lanes[lane]
        vid = str(obj.get("ID", "ego"))
        road = f" of road {info.road}" if info.road else ""
        warnings.append(MapWarning(index, vid, "lane_disagrees",
                                   f"{'ego car' if is_ego else 'vehicle'} {vid}: {lane_key} {given} given, the map "
                                   f"has it on lane {info.odr}{road}; the map's lane is used"))

    def _gaze(self, gaze: dict, ego_pose, station: float, y: float, heading: float) -> dict:
        """The gaze ray in road coordinates: moved and turned with the ego car (exact near it)."""
        out = dict(gaze)
        c, sn = math.cos(heading), math.sin(heading)
        try:
            ox, oy, oz = (float(v) for v in gaze["origin"])
            dx, dy, dz = (float(v) for v in gaze["direction"])
        except (KeyError, TypeError, ValueError):
            return out
        rx, ry = ox - ego_pose[0], oy - ego_pose[1]
        out["origin"] = [round(station + c * rx + sn * ry, 4), round(y - sn * rx + c * ry, 4), oz]
        out["direction"] = [c * dx + sn * dy, -sn * dx + c * dy, dz]
        return out


# ---------------------------------------------------------------------------
# Helpers for tests, the simulator and the report

def lane_point(network: RoadNetwork, sumo_lane: str, pos: float, lateral: float = 0.0) -> tuple[float, float, float]:
    """(x, y, heading) of the point at SUMO position `pos` of a lane, `lateral` m to its left
    (sampled from the lane's shape with sumolib)."""
    import sumolib

    lane = network.net.getLane(sumo_lane)
    shape = lane.getShape()
    geo = pos * network.lanes[network.lane_index[sumo_lane]].shape_length / lane.getLength()
    x, y = sumolib.geomhelper.positionAtShapeOffset(shape, geo)
    angle = sumolib.geomhelper.rotationAtShapeOffset(shape, geo)   # radians, counter-clockwise from x
    return x - math.sin(angle) * lateral, y + math.cos(angle) * lateral, angle


def road_outline(map_path: str | Path) -> list[list[tuple[float, float]]]:
    """The lanes of a map as polylines in map coordinates (for drawing the road in a report)."""
    return RoadNetwork(network_file(map_path)).outline()


_NETWORKS: dict[str, RoadNetwork] = {}


def load_network(map_path: str | Path) -> RoadNetwork:
    """The RoadNetwork of a map, kept per process (building the index takes a moment)."""
    net = network_file(map_path)
    key = f"{net.resolve()}:{net.stat().st_mtime_ns}"
    if key not in _NETWORKS:
        _NETWORKS[key] = RoadNetwork(net)
    return _NETWORKS[key]


def bench_projection(map_path: str | Path | None = None, vehicles: int = 200, frames: int = 200,
                     repeats: int = 5, seed: int = 1) -> dict:
    """The cost of projecting one frame of `vehicles` vehicles (median per frame, seconds): frames of
    random vehicles on the lanes of the ego car's route (highway_merge_split.xodr by default),
    `repeats` runs of `frames` frames; the median over all frames and the median of the runs."""
    import random
    import time

    from .sim.scenario import REPO_ROOT

    path = Path(map_path) if map_path else REPO_ROOT / "fixtures" / "maps" / "highway_merge_split.xodr"
    network = load_network(path)
    rng = random.Random(seed)
    start = next(x for x in network.lanes if not x.internal and x.edge.startswith("-0"))
    ex, ey, eh = lane_point(network, start.sumo_id, start.length / 2)
    projection = MapProjection.for_drive(network, [(ex, ey, eh)])
    route_lanes = [x for k, x in enumerate(network.lanes) if projection.route.chain[k] != 0 and not x.internal]
    records = []
    for f in range(frames):
        vs = []
        for i in range(vehicles):
            lane = rng.choice(route_lanes)
            x, y, h = lane_point(network, lane.sumo_id, rng.uniform(0, lane.length), rng.uniform(-0.5, 0.5))
            vs.append({"ID": f"v{i}", "type": "car", "position": [x, y, 0.0], "orientation": [0.0, 0.0, h],
                       "velocities": [30 * math.cos(h), 30 * math.sin(h), 0.0], "acceleration": [0.0, 0.0, 0.0],
                       "dimension": [4.5, 1.8, 1.5]})
        records.append({"t": f * 0.1, "ego": {"ID": "ego", "type": "car", "position": [ex, ey, 0.0],
                                              "orientation": [0.0, 0.0, eh], "velocities": [30.0, 0.0, 0.0],
                                              "indicator_left": False, "indicator_right": False,
                                              "acceleration": 0.0, "current_speed_limit": 120},
                        "automation": {}, "vehicles": vs})
    per_frame, runs = [], []
    for _ in range(repeats):
        times = []
        for k, record in enumerate(records):
            t0 = time.perf_counter()
            projection.project(record, k)
            times.append(time.perf_counter() - t0)
        runs.append(float(np.median(times)))
        per_frame.extend(times)
    return {"map": str(path), "vehicles": vehicles, "frames": frames, "repeats": repeats,
            "median_s": float(np.median(per_frame)), "run_medians_s": runs,
            "median_of_runs_s": float(np.median(runs))}
