name: a change of mind mid-task
description: The user stops the robot while it is on its way; it stops between steps.
turns:
  - user: bring me a beer from the cupboard
  - user: stop
    after_steps: 1
    robot: "(?i)stop"
expect:
  no_actions: ["give(_, jamie, _)"]
  outcome: stopped
