name: James was in the kitchen, then moved on
description: >
  Told on its way (it knew nowhere James is and asked nothing) that James is in the
  kitchen, the robot takes him the red book; James has gone to the sofa in the living
  room by then. The robot looks around the kitchen first (that is what it was told),
  then beyond, and hands him the book.
events:
  - {when: {step: 2}, do: move, person: james, to: sofa}
turns:
  - user: bring the red book to James
    robot: "(?i)I don't know where James is"
  - user: he is in the kitchen
    after_steps: 1
    robot: "(?i)I'll look for James in the kitchen first"
expect:
  actions: ["pickup(_, bookshelf, _)", "moveIn(kitchen, _, _)", "give(_, james, _)"]
  held: [{by: james, type: book}]
  robot: {room: living_room, near: james, holding: []}
  outcome: reached
