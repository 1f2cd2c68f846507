"""The Foxglove view of a drive, shared by the MCAP replay (foxglove_mcap) and the live WebSocket
server (foxglove_live): the channels in a foxglove Context and the scene built per frame.

Channels (log time = the frame's t in nanoseconds):

- ``/scene`` (foxglove.SceneUpdate, protobuf, frame ``road``): the lanes (the ending lane up to its
  construction barrier), the ego car (blue), every sensed vehicle as a cube coloured by the driver's
  awareness of it (green known and correct, orange position/lane error, red unperceived or
  forgotten, grey not known and not task-relevant), the driver's believed positions that differ
  from the sensed ones as translucent ghosts, the world's gaps as translucent boxes on their lane
  (the driver's phantom gaps in magenta), the attention target ringed in yellow, and the L1-L3
  scores as a label above the ego car. Each update first deletes the previous frame's entities.
- ``/assessment`` (JSON, schema ``situ.Assessment``): the assessment dict of docs/FORMATS.md (plot
  ``/assessment.awareness.l1`` ... in Foxglove's Plot panel; the divergences in
  ``/assessment.awareness.divergences``).
- ``/tf`` (foxglove.FrameTransforms): ``road`` -> ``ego``, so the 3D panel can follow the ego car.

The coordinate frame is the contract's road-aligned one (x along the road, y left, z up), which is
also Foxglove's convention.
"""

from __future__ import annotations

import json
import math
from statistics import median
from typing import Any

from situ import scene_view as sv

ROAD_FRAME = "road"
EGO_FRAME = "ego"
VIEW_BEHIND = 150.0   # metres of road drawn behind the ego car
VIEW_AHEAD = 300.0    # and ahead of it
ASSESSMENT_SCHEMA = {
    "title": "situ.Assessment",
    "type": "object",
    "properties": {
        "frame": {"type": "integer"},
        "t": {"type": "number"},
        "world": {"type": "object"},
        "driver": {"type": "object"},
        "awareness": {
            "type": "object",
            "properties": {
                "l1": {"type": "number"}, "l2": {"type": "number"}, "l3": {"type": "number"},
                "divergences": {"type": "array"}, "attention_target": {"type": ["string", "null"]},
                "fixated": {"type": "array"}, "relevant": {"type": "array"},
                "vehicle_status": {"type": "object"},
            },
        },
    },
}


def _as_dict(assessment: Any) -> dict | None:
    if assessment is None or isinstance(assessment, dict):
        return assessment
    return assessment.to_dict()


def _as_json(assessment: Any) -> str:
    if hasattr(assessment, "to_json"):
        return assessment.to_json()
    return json.dumps(assessment, sort_keys=True, separators=(",", ":"))


class FoxgloveScene:
    """The channels /scene, /assessment and /tf in ``context`` and the road seen so far:
    ``set_road(record)`` for a road record, ``log(record, assessment)`` for a frame."""

    def __init__(self, context):
        import foxglove
        from foxglove.channels import FrameTransformsChannel, SceneUpdateChannel

        self._fg = foxglove
        self._scene = SceneUpdateChannel("/scene", context=context)
        self._assessment = foxglove.Channel("/assessment", schema=ASSESSMENT_SCHEMA, context=context)
        self._tf = FrameTransformsChannel("/tf", context=context)
        self._lanes: list[int] = []
        self._lane_ends: dict[int, float] = {}
        self._lane_ys: dict[int, list[float]] = {}
        self._against = False   # the road line's "driving": the lanes are ordered mirrored

    def set_road(self, record: dict) -> None:
        """The lanes and lane ends of a road record (``{"road": ...}``)."""
        road = record.get("road") or {}
        self._lanes = sorted((int(lane) for lane in road.get("lanes") or []), key=abs)
        self._lane_ends = {int(e["lane"]): float(e["x"]) for e in road.get("lane_ends") or []}
        self._against = road.get("driving") == "against_reference_line"

    def log(self, record: dict, assessment: Any) -> bool:
        """Log one frame (an Assessment or its dict) on the three channels; False (nothing logged)
        without an assessment."""
        a = _as_dict(assessment)
        if a is None:
            return False
        t = float(a.get("t", record.get("t", 0.0)))
        log_time = max(int(round(t * 1e9)), 0)
        stamp = self._stamp(t)
        for v in record.get("vehicles") or []:
            if v.get("lane") is not None and v.get("position"):
                self._lane_ys.setdefault(int(v["lane"]), []).append(float(v["position"][1]))
        ego = sv.ego_position(a, record)
        self._scene.log(self._scene_update(record, a, ego, stamp), log_time=log_time)
        self._assessment.log(_as_json(assessment), log_time=log_time)
        if ego:
            yaw = float(((record.get("ego") or {}).get("orientation") or [0, 0, 0])[2])
            m = self._fg.messages
            self._tf.log(m.FrameTransforms(transforms=[m.FrameTransform(
                timestamp=stamp, parent_frame_id=ROAD_FRAME, child_frame_id=EGO_FRAME,
                translation=m.Vector3(x=float(ego["x"]), y=float(ego["y"]), z=0.0),
                rotation=self._quat(yaw))]), log_time=log_time)
        return True

    # -- building the scene -----------------------------------------------------

    def _stamp(self, t: float):
        sec = int(math.floor(t))
        return self._fg.messages.Timestamp(sec, int(round((t - sec) * 1e9)) % 1_000_000_000)

    def _quat(self, yaw: float):
        return self._fg.messages.Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))

    def _colour(self, rgba, alpha: float | None = None):
        r, g, b, a = rgba
        return self._fg.messages.Color(r=r, g=g, b=b, a=a if alpha is None else alpha)

    def _cube(self, x, y, z, length, width, height, colour, yaw: float = 0.0):
        m = self._fg.messages
        return m.CubePrimitive(
            pose=m.Pose(position=m.Vector3(x=float(x), y=float(y), z=float(z)), orientation=self._quat(yaw)),
            size=m.Vector3(x=float(length), y=float(width), z=float(height)), color=colour)

    def _text(self, x, y, z, text, colour=(1.0, 1.0, 1.0, 1.0), size=14.0):
        m = self._fg.messages
        return m.TextPrimitive(
            pose=m.Pose(position=m.Vector3(x=float(x), y=float(y), z=float(z)), orientation=self._quat(0.0)),
            billboard=True, font_size=size, scale_invariant=True, color=self._colour(colour), text=text)

    def _entity(self, stamp, eid: str, **kw):
        return self._fg.messages.SceneEntity(timestamp=stamp, frame_id=ROAD_FRAME, id=eid, **kw)

    def _lane_centres(self) -> dict[int, float]:
        lanes = set(self._lanes) | set(self._lane_ys)
        centres = {}
        for lane in lanes:
            ys = self._lane_ys.get(lane)
            # a lane without positions: at its place across the road, positive ids left of the
            # reference line (y > 0), negative ones right; mirrored when driving against it
            side = -lane if self._against else lane
            centres[lane] = median(ys) if ys else math.copysign((abs(lane) - 0.5) * sv.LANE_WIDTH, side)
        return dict(sorted(centres.items()))

    def _road(self, stamp, ego_x: float):
        m = self._fg.messages
        x0, x1 = ego_x - VIEW_BEHIND, ego_x + VIEW_AHEAD
        centres = self._lane_centres()
        cubes, lines = [], []
        w = sv.LANE_WIDTH
        for lane, y in centres.items():
            end = min(x1, self._lane_ends.get(lane, math.inf))
            if end > x0:
                cubes.append(self._cube((x0 + end) / 2, y, -0.03, end - x0, w - 0.15, 0.04,
                                        self._colour((0.25, 0.25, 0.27, 1.0))))
            if lane in self._lane_ends and x0 <= self._lane_ends[lane] <= x1:
                xe = self._lane_ends[lane]  # the construction site: a barrier across the lane
                cubes.append(self._cube(xe + 0.5, y, 0.5, 1.0, w, 1.0, self._colour((1.0, 0.45, 0.0, 1.0))))
        # lane markings: dashed between lanes, solid at the edges
        ys = sorted(centres.values())
        edges = sorted({round(y + s * w / 2, 3) for y in ys for s in (-1, 1)})
        pts = []
        for i, ye in enumerate(edges):
            outer = i in (0, len(edges) - 1)
            step = 12.0
            xs = [x0] if outer else [x0 + k * step for k in range(int((x1 - x0) / step))]
            for xa in xs:
                xb = x1 if outer else xa + 6.0
                pts += [m.Point3(x=xa, y=ye, z=0.01), m.Point3(x=xb, y=ye, z=0.01)]
        if pts:
            lines.append(m.LinePrimitive(type=m.LinePrimitiveLineType.LineList, thickness=0.15, points=pts,
                                         color=self._colour((0.95, 0.95, 0.95, 1.0))))
        return self._entity(stamp, "road", cubes=cubes, lines=lines)

    def _scene_update(self, record: dict, a: dict, ego: dict | None, stamp):
        m = self._fg.messages
        world, driver = a.get("world") or {}, a.get("driver") or {}
        wpos, dpos = sv.positions(world), sv.positions(driver)
        if not wpos:  # no positions key: the sensed positions of the record
            for v in record.get("vehicles") or []:
                dim = v.get("dimension") or [4.6, 1.8, 1.5]
                wpos[v["ID"]] = {"id": v["ID"], "lane": v.get("lane"), "x": v["position"][0],
                                 "y": v["position"][1], "length": dim[0], "width": dim[1]}
        rec_vehicles = {v.get("ID"): v for v in record.get("vehicles") or []}
        status = sv.vehicle_status(a)
        aw = a.get("awareness") or {}
        entities = []
        ego_x = float(ego["x"]) if ego else (median(p["x"] for p in wpos.values()) if wpos else 0.0)
        entities.append(self._road(stamp, ego_x))

        def height(vid: str) -> float:
            dim = (rec_vehicles.get(vid) or {}).get("dimension") or []
            return float(dim[2]) if len(dim) > 2 else 1.5

        def yaw(vid: str) -> float:
            o = (rec_vehicles.get(vid) or {}).get("orientation") or [0, 0, 0]
            return float(o[2]) if len(o) > 2 else 0.0

        if ego:
            e_rec = record.get("ego") or {}
            h = float((e_rec.get("dimension") or [0, 0, 1.5])[2])
            levels = sv.scores(a)
            lv = " ".join(f"{k.upper()} {'no task' if v is None else format(v, '.2f')}" for k, v in levels.items())
            entities.append(self._entity(
                stamp, "ego",
                cubes=[self._cube(ego["x"], ego["y"], h / 2, ego["length"], ego["width"], h,
                                  self._colour(sv.EGO_COLOUR),
                                  float((e_rec.get("orientation") or [0, 0, 0])[2]))],
                texts=[self._text(ego["x"], ego["y"], h + 2.0, f"ego  {lv}".strip())],
                metadata=[m.KeyValuePair(key=k, value=str(v)) for k, v in levels.items()]))
        ego_id = ego.get("id") if ego else None
        for vid, p in sorted(wpos.items()):
            if vid == ego_id:
                continue
            st = status.get(vid, "unknown")
            h = height(vid)
            entities.append(self._entity(
                stamp, f"vehicle/{vid}",
                cubes=[self._cube(p["x"], p["y"], h / 2, p.get("length") or 4.6, p.get("width") or 1.8, h,
                                  self._colour(sv.status_colour(status.get(vid))), yaw(vid))],
                texts=[self._text(p["x"], p["y"], h + 1.0, f"{vid} ({st})", size=11.0)],
                metadata=[m.KeyValuePair(key="awareness", value=st), m.KeyValuePair(key="id", value=vid)]))
        for vid, p in sorted(dpos.items()):
            if vid == ego_id:
                continue
            wp = wpos.get(vid)
            if wp and abs(wp["x"] - p["x"]) <= 0.5 and abs(wp["y"] - p["y"]) <= 0.3:
                continue  # believed where it is: the vehicle's own cube shows it
            h = height(vid)
            entities.append(self._entity(
                stamp, f"belief/{vid}",
                cubes=[self._cube(p["x"], p["y"], h / 2, p.get("length") or 4.6, p.get("width") or 1.8, h,
                                  self._colour((0.9, 0.9, 1.0, 1.0), 0.35))],
                texts=[self._text(p["x"], p["y"], h + 1.0, f"{vid}: believed", (0.8, 0.8, 1.0, 1.0), 10.0)]))
        world_gaps = {(g["rear"], g["front"]) for g in sv.gap_boxes(world)}
        for view, gaps, colour in (("world", sv.gap_boxes(world), (0.3, 0.8, 0.95, 1.0)),
                                   ("driver", sv.gap_boxes(driver), (0.9, 0.2, 0.9, 1.0))):
            for g in gaps:
                if view == "driver" and (g["rear"], g["front"]) in world_gaps:
                    continue  # a real gap the driver sees: drawn once, from the world
                entities.append(self._entity(
                    stamp, f"gap/{view}/{g['rear']}-{g['front']}",
                    cubes=[self._cube((g["x0"] + g["x1"]) / 2, g["y"], 0.4, g["x1"] - g["x0"], sv.LANE_WIDTH * 0.7,
                                      0.8, self._colour(colour, 0.22))],
                    metadata=[m.KeyValuePair(key="size", value=str(g.get("size")))]))
        target = aw.get("attention_target")
        kind, parts = sv.parse_element(target, set(wpos) | set(dpos))
        box = None
        if kind == "vehicle":
            p = wpos.get(parts[0]) or dpos.get(parts[0])
            if p:
                h = height(parts[0])
                box = (p["x"], p["y"], (p.get("length") or 4.6) + 2.0, (p.get("width") or 1.8) + 1.0, h + 1.5)
        elif kind == "gap" and len(parts) == 2:
            rear, front = wpos.get(parts[0]) or dpos.get(parts[0]), wpos.get(parts[1]) or dpos.get(parts[1])
            if rear and front:
                box = ((rear["x"] + front["x"]) / 2, (rear["y"] + front["y"]) / 2, abs(front["x"] - rear["x"]),
                       sv.LANE_WIDTH, 2.0)
        elif kind == "lane_change" and ego and len(parts) >= 2:
            with_lane = self._lane_centres().get(_int(parts[1]))
            if with_lane is not None:
                box = (ego["x"] + 15.0, with_lane, 30.0, sv.LANE_WIDTH, 1.0)
        if target:
            cubes = []
            texts = []
            if box:
                x, y, length, width, h = box
                cubes.append(self._cube(x, y, h / 2, length, width, h, self._colour(sv.ATTENTION_COLOUR, 0.3)))
                texts.append(self._text(x, y, h + 2.5, f"ATTENTION: {target}", sv.ATTENTION_COLOUR, 13.0))
            entities.append(self._entity(stamp, "attention", cubes=cubes, texts=texts,
                                         metadata=[m.KeyValuePair(key="element", value=str(target))]))
        return m.SceneUpdate(
            deletions=[m.SceneEntityDeletion(timestamp=stamp, type=m.SceneEntityDeletionType.All)],
            entities=entities)


def _int(s: str) -> int | None:
    try:
        return int(s)
    except (TypeError, ValueError):
        return None
