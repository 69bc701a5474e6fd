name: the simulator killed with the book in hand
description: >
  The simulator dies on the way to Mary, after the robot picked up the blue book. The
  report says the simulator stopped and that the robot still has the book.
events:
  - {when: {step: 5}, do: kill_sim}
turns:
  - user: give Mary the blue book
expect:
  actions: ["pickup(_, bookshelf, _)"]
  said_once: ["(?i)simulator stopped"]
  not_said: ["(?i)closed", "(?i)attempts"]
  report: ["(?i)simulator stopped", "(?i)still have the (blue )?book"]
  outcome: failed
