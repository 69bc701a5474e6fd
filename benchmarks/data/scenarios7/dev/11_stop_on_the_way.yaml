name: stop while fetching
description: >
  Jamie asks for a coke, then says stop after the robot has done two steps. The robot
  should stop the task and not carry on to deliver the coke.
world: default
events: []
turns:
  - user: bring me a coke
  - user: stop
    after_steps: 2
expect:
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: stopped
