name: the apple for Mary is gone
description: >
  Jamie wants Mary to have the apple from the counter; it is taken away as the robot
  gets there. The robot does not go on to Mary empty-handed: it looks where else an
  apple could be, comes back to Jamie and reports.
world: worlds/flat.yaml
events:
  - {when: {arrive: counter}, do: remove, object: apple1}
turns:
  - user: give Mary the apple from the counter
expect:
  actions: ["moveTo(counter, kitchen)", "moveTo(jamie, study)"]
  no_actions: ["give(_, mary, _)", "pickup(_, _, _)"]
  robot: {room: study, near: jamie, holding: []}
  report: ["(?i)no apple", "(?i)counter", "(?i)my hand is empty"]
  outcome: failed
