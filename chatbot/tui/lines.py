"""A scroll view of styled text lines, drawn with Textual's line API.

Only the lines in sight are rendered, and changing the text mounts nothing: the plan
and knowledge panels are these, so a new plan or a few hundred beliefs cost the event
loop next to nothing. The text can be selected with the mouse and copied, as in any
Textual widget: each line carries its offsets in the text, and the selection is drawn.
"""

from __future__ import annotations

from rich.segment import Segment
from rich.style import Style as RichStyle
from textual.scroll_view import ScrollView
from textual.selection import Selection
from textual.strip import Strip


class LinesView(ScrollView):
    """Subclasses say what line ``index`` is: (component class or "", text), or None."""

    def line_at(self, index: int) -> tuple[str, str] | None:
        raise NotImplementedError

    def render_line(self, y: int) -> Strip:
        scroll_x, scroll_y = self.scroll_offset
        width = self.scrollable_content_region.width
        index = scroll_y + y
        line = self.line_at(index)
        if line is None:
            return Strip.blank(width, self.rich_style)
        component, text = line
        style = self.rich_style
        if component:
            style += self.get_component_rich_style(component)
        segments = [Segment(text, style)]
        span = None if self.text_selection is None else self.text_selection.get_span(index)
        if span is not None:
            start, end = min(span[0], len(text)), len(text) if span[1] < 0 else span[1]
            if start < end:
                chosen = style + self._selection_style()
                segments = [
                    Segment(text[:start], style),
                    Segment(text[start:end], chosen),
                    Segment(text[end:], style),
                ]
        strip = Strip(segments, len(text))
        # the offsets tell the screen which character of the text is under the mouse
        return strip.crop_extend(scroll_x, scroll_x + width, self.rich_style).apply_offsets(
            scroll_x, index
        )

    def _selection_style(self) -> RichStyle:
        """Return the theme's selection colours over this view's background.

        The theme gives a half-transparent background and a transparent foreground (the
        text keeps its colour); as a Rich style that would be the text in its background.
        """
        styles = self.screen.get_component_styles("screen--selection")
        background = self.background_colors[1] + styles.background
        foreground = styles.color
        return RichStyle(
            bgcolor=background.rich_color,
            color=foreground.rich_color if foreground.a > 0 else None,
        )

    def get_selection(self, selection: Selection) -> tuple[str, str] | None:
        """Return the selected part of the text (all of it, not only what is in sight)."""
        lines: list[str] = []
        while (line := self.line_at(len(lines))) is not None:
            lines.append(line[1])
        return selection.extract("\n".join(lines)), "\n"

    def selection_updated(self, selection: Selection | None) -> None:
        self.refresh()
