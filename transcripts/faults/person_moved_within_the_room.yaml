name: Mary moves across the living room
description: >
  As the robot comes into the living room, Mary gets up from the sofa and goes to the
  living table. The robot finds her there and gives her the book.
events:
  - {when: {step: 4}, do: move, person: mary, to: living_table}
turns:
  - user: give Mary the blue book
expect:
  held: [{by: mary, type: book}]
  robot: {room: living_room, near: mary, holding: []}
  outcome: reached
