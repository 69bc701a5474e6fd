"""The recording's clock: sim seconds, steps started and tasks begun, never going back.

A sim's own clock and step count restart at 0 with each new house (/reset, /world),
but a recording goes on: when a frame's clock is behind the last one, a new house has
begun, and its times are counted on from where the recording stood.
"""

from __future__ import annotations

from dataclasses import dataclass

import rerun as rr

from chatbot.telemetry.paths import TIMELINE_SIM, TIMELINE_STEP, TIMELINE_TASK

NEW_HOUSE_GAP_S = 1.0
"""Sim seconds between the last frame of one house and the first of the next: no two
poses of the robot at one time, and the reset shows on the timeline."""


@dataclass
class Clock:
    """Where the recording stands on its three timelines (see paths.py)."""

    sim_s: float = 0.0
    step: int = 0
    task: int = 0
    houses: int = 0
    """Houses seen: 1 after the first frame, one more after each restart."""
    _offset_s: float = 0.0
    _offset_steps: int = 0
    _raw_s: float = -1.0
    _raw_steps: int = 0

    def at_frame(self, raw_s: float, raw_steps: int) -> bool:
        """Move to a frame's sim time and step count; return True if a new house began."""
        restarted = self.houses > 0 and (raw_s < self._raw_s or raw_steps < self._raw_steps)
        if restarted:
            # the new house's steps may have begun (the executive said so) before its
            # first frame: those are counted already
            self._offset_s = self.sim_s + NEW_HOUSE_GAP_S
            self._offset_steps = self.step - raw_steps
        if restarted or self.houses == 0:
            self.houses += 1
        self._raw_s, self._raw_steps = raw_s, raw_steps
        # max: the executive may have counted a step the sim's frame does not show yet
        self.sim_s = max(self.sim_s, self._offset_s + raw_s)
        self.step = max(self.step, self._offset_steps + raw_steps)
        return restarted

    def begin_step(self) -> None:
        self.step += 1

    def begin_task(self) -> None:
        self.task += 1

    def stamp(self, stream: rr.RecordingStream) -> None:
        """Set the stream's timelines (per thread in rerun) to where the clock stands."""
        stream.set_time(TIMELINE_SIM, duration=self.sim_s)
        stream.set_time(TIMELINE_STEP, sequence=self.step)
        stream.set_time(TIMELINE_TASK, sequence=self.task)
