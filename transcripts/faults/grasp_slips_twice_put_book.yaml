name: a book that cannot be put away
description: >
  Asked to put the red book on the desk, the robot cannot grasp it twice; the book
  stays on the bookshelf and the robot says so to Jamie at the desk.
events:
  - {do: fail_grasp, object: book2, times: 2}
turns:
  - user: put the red book on the desk
expect:
  actions: ["pickup(_, bookshelf, _)", "pickup(_, bookshelf, _)"]
  no_actions: ["putdown(_, desk, _)"]
  placed: [{type: book, on: bookshelf, count: 2}]
  robot: {near: jamie, holding: []}
  report: ["(?i)could not pick up the (red )?book", "(?i)my hand is empty"]
  outcome: failed
