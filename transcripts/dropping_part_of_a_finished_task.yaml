name: dropping a part of a task already done starts nothing
description: >
  Jamie has the red book taken to Mary and then an apple brought. Once both are done,
  "actually skip the apple" has nothing left to change: the robot says what it did and
  that it is doing nothing now. Before, it replanned the rest ("bring Mary the red book")
  and, Mary holding the only red book, searched the whole house for another.
world: default
turns:
  - user: could you take the red book to Mary and after that bring me an apple
    robot: "(?i)red book"
  - user: actually skip the apple
    robot: "(?i)^I've already brought you an apple, and I'm not doing anything now, so there's nothing to change\\.$"
expect:
  held: [{by: mary, type: book}, {by: jamie, type: apple}]
  no_actions: ["findObj(_, guest_bed)"]
  not_said: ["(?i)I won't", "(?i)OK, I will bring Mary the red book\\.$"]
  outcome: reached
