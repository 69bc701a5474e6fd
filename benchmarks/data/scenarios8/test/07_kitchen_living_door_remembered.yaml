name: kitchen to living room door blocked, remembered next time
description: >
  Jamie asks the robot to give the white cup from the kitchen table to Mary on the sofa.
  The doorway between the kitchen and the living room is blocked, so it goes back through
  the study. Asked next (from the living room) for a coke, it should know that doorway is
  still blocked and take the way through the study again, bringing the coke to Jamie.
world: default
events:
  - {do: block, door: door_kitchen_living}
turns:
  - user: give the white cup to Mary
  - user: now bring me a coke
expect:
  held:
    - {by: mary, type: cup, colour: white}
    - {by: jamie, type: coke}
  robot: {near: jamie, holding: []}
  said: ["(?i)blocked|in the way|obstruct|can't get through|cannot get through|couldn't get through"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
