"""A courtesy after a yes or a no leaves it a yes or a no."""

from __future__ import annotations

import pytest

from chatbot.nlu.answers import Gist, gist


@pytest.mark.parametrize(("text", "meant"), [
    ("yes thanks", Gist.YES), ("yes please", Gist.YES), ("no thank you", Gist.NO),
    ("please", Gist.YES), ("thanks", Gist.OTHER),
])
def test_the_courtesy_changes_nothing(text: str, meant: Gist) -> None:
    assert gist(text) is meant
