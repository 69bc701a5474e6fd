"""The viewer's layout (a rerun blueprint), sent with every recording.

Left: the house in 3D (the robot from its URDF with its camera's frustum, its path,
detections, beliefs and assumptions) above the head camera and its segmentation.
Right: the current step and the progress counters above the plan and the knowledge
in words (their atoms in tabs beside them), then the conversation and the event log.
Views name the entity paths the recorders write, so a renamed path shows up here as an
empty view, and in the tests.
"""

from __future__ import annotations

import rerun.blueprint as rrb

from chatbot.telemetry.paths import (
    CAMERA_RGB,
    CAMERA_SEGMENTATION,
    CURRENT_STEP,
    DETECTIONS,
    DIALOGUE,
    EVENT_LOG,
    HOUSE,
    KNOWLEDGE,
    KNOWLEDGE_ATOMS,
    KNOWLEDGE_TEXT,
    PLAN,
    PLAN_ATOMS,
    PROGRESS,
    ROBOT,
    ROBOT_COLLISIONS,
    ROBOT_PATH,
    TIMELINE_SIM,
)

SCENE_CONTENTS = (
    f"+ /{HOUSE}/**",
    f"+ /{ROBOT}/**",
    f"- /{ROBOT_COLLISIONS}/**",
    f"+ /{ROBOT_PATH}/**",
    f"+ /{DETECTIONS}",
    f"+ /{KNOWLEDGE}/**",
    f"- /{KNOWLEDGE_TEXT}",
    f"- /{KNOWLEDGE_ATOMS}",
)
"""What the 3D view shows: the house, the robot with its camera, what it sees and knows."""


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
        rrb.TextDocumentView(name="Plan as atoms", origin=f"/{PLAN_ATOMS}"),
        rrb.TextDocumentView(name="Knowledge as facts", origin=f"/{KNOWLEDGE_ATOMS}"),
    )
    talk = rrb.Tabs(
        rrb.TextLogView(name="Conversation", origin=f"/{DIALOGUE}"),
        rrb.TextLogView(name="Events", origin=f"/{EVENT_LOG}"),
    )
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(scene, camera, row_shares=[3, 1]),
            rrb.Vertical(progress, documents, talk, row_shares=[2, 2, 2]),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(timeline=TIMELINE_SIM),
    )
