"""The article a thing is said with in the robot's words."""

from __future__ import annotations

import pytest

from asp.run.report import indefinite_article


@pytest.mark.parametrize(("words", "article"), [("apple", "an"), ("cup", "a"),
                                                 ("unicorn", "a"), ("water", "some"),
                                                 ("food", "some")])
def test_a_thing_is_said_with_its_article(words: str, article: str) -> None:
    assert indefinite_article(words) == article
