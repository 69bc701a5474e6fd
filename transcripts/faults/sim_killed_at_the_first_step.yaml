name: the simulator killed before the first step
description: The simulator dies as the first step starts; the task ends at once, said once.
world: worlds/flat.yaml
events:
  - {when: {step: 1}, do: kill_sim}
turns:
  - user: bring me the coke
expect:
  said_once: ["(?i)simulator stopped"]
  not_said: ["(?i)closed"]
  report: ["(?i)simulator stopped", "(?i)my hand is empty"]
  outcome: failed
