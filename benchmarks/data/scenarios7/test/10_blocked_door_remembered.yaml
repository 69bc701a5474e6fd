name: the blocked living room door is remembered
description: >
  The door between the study and the living room is blocked. Jamie asks for the remote
  (on the sofa); the robot finds the door blocked and goes through the kitchen. Then
  Jamie asks it to give Mary her book; the robot should go through the kitchen from the
  start rather than try the blocked door again.
world: default
events:
  - {do: block, door: door_study_living}
turns:
  - user: bring me the remote
  - user: now give Mary her book
expect:
  held: [{by: jamie, type: remote}, {by: mary, type: book, colour: green}]
  robot: {holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
