name: after that, another room
description: >-
  "Go to the dining room." then "After that, go to the guest bedroom.": the lead-in
  said apart by a comma still makes the move more of the task, so the dining room
  is a place on the way (a waypoint) and the robot ends in the guest bedroom (said
  while it goes; once a task is done, a move is a new task anyway). Before,
  the comma cut "after that" off as a remark and the second move replaced the first.
world: default
turns:
  - user: Go to the dining room.
    robot: "(?i)^OK, I will go to the dining room"
  - user: After that, go to the guest bedroom.
    after_steps: 1
    robot: "(?i)go to the dining room, then go to the guest bedroom"
expect:
  robot: {room: guest_bedroom}
  report: "(?i)done: go to the dining room, then go to the guest bedroom"
  outcome: reached
