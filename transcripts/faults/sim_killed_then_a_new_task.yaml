name: a task after the simulator died
description: >
  The simulator dies in the first task; the second task ends at its first step with
  the same plain words, not with retries against a dead simulator.
world: worlds/flat.yaml
events:
  - {when: {step: 2}, do: kill_sim}
turns:
  - user: bring me the coke
  - user: bring me the apple from the counter
expect:
  not_said: ["(?i)closed", "(?i)attempts"]
  report: ["(?i)simulator stopped"]
  outcome: failed
