name: finding Mary after she moved
description: >
  Jamie asks the robot to find Mary; she has gone from the sofa to the dining table.
  The robot looks where she was said to be, then searches on until it finds her.
events:
  - {when: {step: 1}, do: move, person: mary, to: dining_table}
turns:
  - user: find Mary
expect:
  actions: ["findPerson(mary, sofa)"]
  robot: {room: dining_room, near: dining_table}
  outcome: reached
