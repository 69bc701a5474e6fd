name: a stranger looked for where she is said to be
description: >
  Jamie asks the robot to bring a book to Lisa in the guest bedroom. The robot has
  never met Lisa: it takes her for a person of the house, looks for her in the guest
  bedroom first (what it is told outranks a guess), finds her there and gives her the
  book. Asked with nowhere said, it would have asked who Lisa is.
turns:
  - user: bring a book to Lisa in the guest bedroom
    robot: "(?i)bring Lisa a book"
expect:
  held: [{by: lisa, type: book}]
  actions: ["findPerson(lisa, guest_bed)", "give(_, lisa, _)"]
  not_said: ["(?i)who is lisa"]
  outcome: reached
