name: the simulator frozen during a search
description: >
  The simulator's process stops whole (as under SIGSTOP) as the robot looks for the
  coke. The watchdog hears no heartbeat for 3 s, gives the simulator up and the
  robot says so, once, long before the 60 s step limit.
world: worlds/flat.yaml
events:
  - {when: {step: 2}, do: freeze_sim}
turns:
  - user: bring me the coke
expect:
  said_once: ["(?i)simulator stopped"]
  report: ["(?i)simulator stopped \\(it gave no sign of life for 3 s\\)"]
  outcome: failed
