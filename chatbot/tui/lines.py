"""A scroll view of styled text lines, drawn with Textual's line API.

Only the lines in sight are rendered, and changing the text mounts nothing: the plan
and knowledge panels are these, so a new plan or a few hundred beliefs cost the event
loop next to nothing.
"""

from __future__ import annotations

from rich.segment import Segment
from textual.scroll_view import ScrollView
from textual.strip import Strip


class LinesView(ScrollView):
    """Subclasses say what line ``index`` is: (component class or "", text), or None."""

    def line_at(self, index: int) -> tuple[str, str] | None:
        raise NotImplementedError

    def render_line(self, y: int) -> Strip:
        scroll_x, scroll_y = self.scroll_offset
        width = self.scrollable_content_region.width
        line = self.line_at(scroll_y + y)
        if line is None:
            return Strip.blank(width, self.rich_style)
        component, text = line
        style = self.rich_style
        if component:
            style += self.get_component_rich_style(component)
        strip = Strip([Segment(text, style)], len(text))
        return strip.crop_extend(scroll_x, scroll_x + width, self.rich_style)
