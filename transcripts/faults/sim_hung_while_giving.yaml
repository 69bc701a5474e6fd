name: the simulator's physics hangs on the way to Mary
description: >
  The physics loop hangs (the process lives, its clock stands still) after the robot
  picked up the coke. The watchdog sees the clock stand still and ends the task.
world: worlds/flat.yaml
events:
  - {when: {step: 5}, do: hang_sim}
turns:
  - user: give Mary the coke
expect:
  actions: ["pickup(_, kitchen_table, _)"]
  said_once: ["(?i)simulator stopped"]
  report: ["(?i)its clock stood still", "(?i)still have the coke"]
  outcome: failed
