name: both ways to Mary blocked, the book in hand
description: >
  The robot has the blue book when it finds both doors out of the study blocked. It
  cannot reach Mary; it tells Jamie so and that it still has the book.
events:
  - {do: block, door: door_study_kitchen}
  - {do: block, door: door_study_living}
turns:
  - user: give Mary the blue book
expect:
  actions: ["pickup(_, bookshelf, _)", "moveTo(jamie, study)"]
  no_actions: ["give(_, mary, _)"]
  robot: {room: study, near: jamie, holding: [book]}
  report: ["(?i)still have the (blue )?book"]
  outcome: failed
