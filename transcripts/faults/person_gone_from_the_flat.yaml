name: Mary has left the flat
description: >
  Mary leaves while the robot takes her the coke. It looks for her at every place in
  the flat, then comes back to Jamie: it could not find her, and it still has the coke.
world: worlds/flat.yaml
events:
  - {when: {step: 2}, do: remove, person: mary}
turns:
  - user: give Mary the coke
expect:
  actions: ["pickup(_, kitchen_table, _)", "findPerson(mary, sofa)", "moveTo(jamie, study)"]
  no_actions: ["give(_, mary, _)"]
  robot: {room: study, near: jamie, holding: [coke]}
  report: ["(?i)could not find Mary", "(?i)looked near the sofa", "(?i)still have the coke"]
  outcome: failed
