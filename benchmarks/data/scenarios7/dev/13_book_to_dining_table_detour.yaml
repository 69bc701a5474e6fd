name: put the red book on the dining table and come back, door blocked
description: >
  Jamie asks the robot to put the red book (on the bookshelf) on the dining table and come
  back. The study-kitchen door is blocked, so it goes through the living room and the
  kitchen. In the end the red book lies on the dining table and the robot is back by Jamie
  with empty hands.
world: default
events:
  - {do: block, door: door_study_kitchen}
turns:
  - user: put the red book on the dining table and come back to me
expect:
  placed: [{type: book, on: dining_table, colour: red}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
