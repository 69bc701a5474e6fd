name: a book that slips once on its way to Mary
description: The blue book slips once off the bookshelf; the second grasp holds and Mary gets it.
events:
  - {do: fail_grasp, object: book1, times: 1}
turns:
  - user: give Mary the blue book
expect:
  actions: ["pickup(_, bookshelf, _)", "pickup(_, bookshelf, _)", "give(_, mary, _)"]
  held: [{by: mary, type: book}]
  robot: {near: mary, holding: []}
  outcome: reached
