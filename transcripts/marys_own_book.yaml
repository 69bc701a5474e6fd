name: Mary's own book
description: >-
  "Her book" is Mary's: the one thing perception knows by its own label (marys_book),
  not any book. The robot looks for it by that label on the desk and hands it over.
turns:
  - user: give Mary her book
    robot: "(?i)I will give Mary her book"
expect:
  held: [{by: mary, type: book}]
  actions: ["pickup(marys_book, desk, _)", "give(marys_book, mary, _)"]
  no_actions: ["pickup(book1, _, _)", "pickup(book2, _, _)"]
  outcome: reached
