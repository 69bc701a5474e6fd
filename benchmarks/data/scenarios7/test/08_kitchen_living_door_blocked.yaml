name: coke to Mary, kitchen-living room door blocked
description: >
  Jamie asks the robot to bring Mary a coke. After taking a coke in the kitchen, the
  direct door from the kitchen to the living room is blocked; the robot should go back
  through the study into the living room and give Mary the coke.
world: default
events:
  - {do: block, door: door_kitchen_living}
turns:
  - user: bring Mary a coke
expect:
  held: [{by: mary, type: coke}]
  robot: {holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
