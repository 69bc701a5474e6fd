name: Mary moves to the dining room mid-task
description: >
  Mary leaves the sofa for the dining table while the robot fetches her book. Not
  finding her where she was, the robot forgets where it thought she was, searches the
  likeliest places as for someone never seen, finds her and gives her the book.
events:
  - {when: {step: 2}, do: move, person: mary, to: dining_table}
turns:
  - user: give Mary the blue book
expect:
  actions: ["pickup(_, bookshelf, _)", "findPerson(mary, sofa)", "give(_, mary, _)"]
  held: [{by: mary, type: book}]
  robot: {room: dining_room, near: mary, holding: []}
  not_said: ["(?i)attempts"]
  outcome: reached
