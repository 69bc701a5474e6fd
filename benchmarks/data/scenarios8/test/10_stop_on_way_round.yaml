name: stopped while going round a blocked door
description: >
  The doorway from the study to the kitchen is blocked. Jamie asks for a coke; the robot
  heads round through the living room, and after a few steps Jamie tells it to stop. A
  person expects it to stop the errand and not deliver a coke.
world: default
events:
  - {do: block, door: door_study_kitchen}
turns:
  - user: bring me a coke
  - user: stop
    after_steps: 3
expect:
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: stopped
