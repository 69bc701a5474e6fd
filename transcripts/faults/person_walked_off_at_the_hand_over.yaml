name: Mary walks off as the robot hands her the book
description: >
  The robot reaches Mary at the sofa; before it can hand her the book she walks over
  to the living table. The hand-over fails; the robot no longer takes itself to be
  next to her, looks for her again and gives her the book.
events:
  - {when: {arrive: mary}, do: move, person: mary, to: living_table}
turns:
  - user: give Mary the blue book
expect:
  actions: ["give(_, mary, _)", "give(_, mary, _)"]
  held: [{by: mary, type: book}]
  robot: {room: living_room, near: mary, holding: []}
  not_said: ["(?i)attempts"]
  outcome: reached
