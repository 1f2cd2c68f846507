"""situ: a driver's situation awareness (L1 perception, L2 interpretation, L3 projection) per frame.

    from situ import Assessor
    assessor = Assessor()
    for record in records:            # docs/FORMATS.md dicts
        assessment = assessor.feed(record)
"""

from .assessment import Assessment, Awareness, Divergence, Gap, LaneChange, Relation, View
from .config import Config
from .frame import Frame, FrameError, Road, parse_frame, parse_road
from .pipeline import Assessor, assess_records

__all__ = ["Assessor", "assess_records", "Assessment", "Awareness", "Divergence", "Gap", "LaneChange",
           "Relation", "View", "Config", "Frame", "FrameError", "Road", "parse_frame", "parse_road"]
