name: the simulator killed while the robot fetches a beer
description: >
  The simulator's process is killed as the robot starts its third step. The robot
  says once that the simulator stopped and ends the task; nothing is retried.
events:
  - {when: {step: 3}, do: kill_sim}
turns:
  - user: bring me the beer from the cupboard
expect:
  said_once: ["(?i)simulator stopped"]
  not_said: ["(?i)closed", "(?i)attempts"]
  report: ["(?i)had to end the task", "(?i)simulator stopped \\(its process ended\\)", "(?i)my hand is empty"]
  outcome: failed
