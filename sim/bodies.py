"""pybullet bodies for the house's primitives: boxes, cylinders, spheres."""

from __future__ import annotations

from typing import Any

import pybullet as pb

from sim.shapes import Rgba, Shape, ShapeKind

Vec3 = tuple[float, float, float]


def box(client: Any, centre: Vec3, half: Vec3, colour: Rgba, mass: float = 0.0) -> int:
    """Return a new box body (static when ``mass`` is 0)."""
    col = client.createCollisionShape(pb.GEOM_BOX, halfExtents=half)
    vis = client.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=colour)
    body: int = client.createMultiBody(mass, col, vis, centre)
    return body


def primitive(client: Any, shape: Shape, colour: Rgba, position: Vec3) -> int:
    """Return a new body of a shape; a movable one rests still and sleeps when it can."""
    hx, _, hz = shape.half_extents
    if shape.kind is ShapeKind.CYLINDER:
        col = client.createCollisionShape(pb.GEOM_CYLINDER, radius=hx, height=2 * hz)
        vis = client.createVisualShape(pb.GEOM_CYLINDER, radius=hx, length=2 * hz, rgbaColor=colour)
    elif shape.kind is ShapeKind.SPHERE:
        col = client.createCollisionShape(pb.GEOM_SPHERE, radius=hx)
        vis = client.createVisualShape(pb.GEOM_SPHERE, radius=hx, rgbaColor=colour)
    else:
        col = client.createCollisionShape(pb.GEOM_BOX, halfExtents=shape.half_extents)
        vis = client.createVisualShape(
            pb.GEOM_BOX, halfExtents=shape.half_extents, rgbaColor=colour
        )
    body: int = client.createMultiBody(shape.mass, col, vis, position)
    if shape.mass > 0:
        # Rolling fruit would leave its furniture; friction keeps the house still.
        # Sleeping lets resting objects cost nothing per step; touching wakes them.
        client.changeDynamics(
            body,
            -1,
            lateralFriction=1.0,
            rollingFriction=0.01,
            spinningFriction=0.01,
            activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING,
        )
    return body
