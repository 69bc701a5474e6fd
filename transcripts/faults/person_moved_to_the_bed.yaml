name: Mary moves to the bed, beside Alex, mid-task
description: >
  Mary leaves the sofa for the bed while the robot fetches her book; Alex already
  stands by the bed. She takes the spot the robot can still get to beside her (not the
  nook between the bed, the nightstand and the wall), the robot searches for her as for
  someone never seen, finds her in the bedroom and gives her the book.
events:
  - {when: {step: 2}, do: move, person: mary, to: bed}
turns:
  - user: give Mary the blue book
expect:
  actions: ["pickup(_, bookshelf, _)", "findPerson(mary, sofa)", "give(_, mary, _)"]
  held: [{by: mary, type: book}]
  robot: {room: bedroom, near: mary, holding: []}
  not_said: ["(?i)attempts", "(?i)no way"]
  outcome: reached
