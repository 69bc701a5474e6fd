"""The viewer's layout (a rerun blueprint), sent with every recording.

Left: the house in 3D (robot, path, detections, beliefs and assumptions) above the head
camera and its segmentation. Right: the current step and the progress counters above
the plan, the knowledge and the event log. Views name the entity paths the recorders
write, so a renamed path shows up here as an empty view, and in the tests.
"""

from __future__ import annotations

import rerun.blueprint as rrb

from chatbot.telemetry.paths import (
    CAMERA_RGB,
    CAMERA_SEGMENTATION,
    CURRENT_STEP,
    DETECTIONS,
    EVENT_LOG,
    HOUSE,
    KNOWLEDGE,
    KNOWLEDGE_TEXT,
    OUTCOME_LOG,
    PLAN,
    PROGRESS,
    ROBOT_ARM,
    ROBOT_BASE,
    ROBOT_PATH,
    TIMELINE_SIM,
)

SCENE_CONTENTS = (
    f"+ /{HOUSE}/**",
    f"+ /{ROBOT_BASE}",
    f"+ /{ROBOT_ARM}",
    f"+ /{ROBOT_PATH}",
    f"+ /{DETECTIONS}",
    f"+ /{KNOWLEDGE}/**",
    f"- /{KNOWLEDGE_TEXT}",
)
"""What the 3D view shows: the house and robot, what it sees, what it knows."""


def default_blueprint() -> rrb.Blueprint:
    """Return the layout the viewer opens on for a semplan recording."""
    scene = rrb.Spatial3DView(name="House", origin="/", contents=list(SCENE_CONTENTS))
    camera = rrb.Horizontal(
        rrb.Spatial2DView(name="Camera", origin=f"/{CAMERA_RGB}"),
        rrb.Spatial2DView(name="Segmentation", origin=f"/{CAMERA_SEGMENTATION}"),
    )
    progress = rrb.Vertical(
        rrb.TextDocumentView(name="Current step", origin=f"/{CURRENT_STEP}"),
        rrb.TimeSeriesView(name="Progress", origin=f"/{PROGRESS}"),
        row_shares=[1, 3],
    )
    documents = rrb.Tabs(
        rrb.TextDocumentView(name="Plan", origin=f"/{PLAN}"),
        rrb.TextDocumentView(name="Knowledge", origin=f"/{KNOWLEDGE_TEXT}"),
    )
    events = rrb.TextLogView(
        name="Events", origin="/plan", contents=[f"+ /{EVENT_LOG}", f"+ /{OUTCOME_LOG}"]
    )
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(scene, camera, row_shares=[3, 1]),
            rrb.Vertical(progress, documents, events, row_shares=[2, 2, 2]),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(timeline=TIMELINE_SIM),
    )
